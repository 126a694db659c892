"""wallpush.fit against `wallpush fit`: the same fit.json (every key and number) for the same log,
options and mapping, the same files when asked for them, and the program's exit-2 line for
every bad-log case of its own suite (tests/cli/test_fit.cpp) and for bad options."""

import json

import pytest

import wallpush
from conftest import SCENARIOS, run_cli

# A 20 s identification log (1 kHz) of the rigid plant, as tests/cli/test_fit.cpp makes it.
LOG_SECONDS = "20"


@pytest.fixture(scope="module")
def logs(wallpush_exe, tmp_path_factory):
    """A canonical log and a three-stream log with its mapping, made by the program."""
    d = tmp_path_factory.mktemp("logs")
    sc = SCENARIOS / "identification-rigid.yaml"
    out = run_cli(wallpush_exe, "run", sc, "--set", f"duration={LOG_SECONDS}", "-o", d / "run", "--no-plots", "-q",
                  "--lab-log", d / "log.csv")
    assert out.returncode == 0, out.stderr
    (d / "sensors.yaml").write_text("seed: 3\nsensor: {rate: 1000, clock_offset: 0.004}\nmocap: {rate: 200}\nfc: {rate: 100}\n")
    out = run_cli(wallpush_exe, "run", sc, "--set", f"duration={LOG_SECONDS}", "-o", d / "run2", "--no-plots", "-q",
                  "--lab-log", d / "lab" / "log.yaml", d / "sensors.yaml")
    assert out.returncode == 0, out.stderr
    return d


# (the program's options, the same as wallpush.fit's keyword arguments). The logs are the
# simulator's at its default integrator (euler), so the fits pass euler (inertia_fit.hpp D1);
# "defaults" passes nothing, to compare the two defaults (zoh, a real vehicle's, on both sides).
OPTION_CASES = [
    ([], {}),
    (["--discretisation", "euler"], {"discretisation": "euler"}),
    (["--fix", "inertia_contact_pitch=0.378", "--free", "thrust_scale", "--smoothing", "0.04", "--slip-threshold", "0.02",
      "--discretisation", "euler"],
     {"fix": {"inertia_contact_pitch": 0.378}, "free": "thrust_scale", "smoothing": 0.04, "slip_threshold": 0.02,
      "discretisation": "euler"}),
]


@pytest.mark.parametrize("args, options", OPTION_CASES, ids=["defaults", "euler", "fix-free-smoothing"])
def test_fit_equals_the_programs_fit_json(wallpush_exe, logs, tmp_path, args, options):
    log = logs / "log.csv"
    out = run_cli(wallpush_exe, "fit", log, "-o", tmp_path / "fit", "--no-plots", "-q", *args)
    assert out.returncode == 0, out.stderr
    expected = json.loads((tmp_path / "fit" / "fit.json").read_text())
    got = wallpush.fit(log, **options)
    assert got == expected
    # fit.json names the filter pair used: zoh when nothing is passed, on both sides.
    assert got["discretisation"] == options.get("discretisation", "zoh")
    # Not a vacuous comparison: the fit found the rigid plant's inertias (the report's vehicle:
    # contact yaw 0.40611 kg m^2 = I_psi + m r^2) to the 8 % of the program's own test.
    assert got["converged"] and got["parameters"]["inertia_contact_yaw"]["value"] == pytest.approx(0.40611, rel=0.08)
    assert got["parameters"]["inertia_contact_pitch"]["fixed"] == ("fix" in options)


def test_the_default_discretisation_is_zoh(logs):
    # Nothing passed is discretisation="zoh" (the same dict: the default is used, not only
    # recorded); on this Euler log it is the wrong filter pair, whose roll inertia is below the
    # euler fit's by the half-sample bias (noise-free -1.28 % of the truth, tests/fit
    # test_inertia_fit.cpp). Measured on this 20 s log (the one tests/cli/test_fit.cpp
    # makes): -1.54 %.
    log = logs / "log.csv"
    by_default = wallpush.fit(log)
    assert by_default == wallpush.fit(log, discretisation="zoh")
    euler = wallpush.fit(log, discretisation="euler")
    assert (by_default["discretisation"], euler["discretisation"]) == ("zoh", "euler")
    roll = by_default["parameters"]["inertia_roll"]["value"] / euler["parameters"]["inertia_roll"]["value"] - 1
    assert -0.025 < roll < -0.005


def test_a_mapped_log_and_the_files_equal_the_programs(wallpush_exe, logs, tmp_path):
    mapping = logs / "lab" / "log.yaml"
    out = run_cli(wallpush_exe, "fit", "--map", mapping, "-o", tmp_path / "cli", "--no-plots", "-q",
                  "--write-vehicle", tmp_path / "cli.yaml", "--discretisation", "euler")
    assert out.returncode == 0, out.stderr
    got = wallpush.fit(None, map=mapping, out=tmp_path / "py", no_plots=True, write_vehicle=tmp_path / "py.yaml",
                       discretisation="euler")
    assert got == json.loads((tmp_path / "cli" / "fit.json").read_text())
    for name in ("fit.json", "accelerations.csv"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name
    assert (tmp_path / "py.yaml").read_bytes() == (tmp_path / "cli.yaml").read_bytes()
    assert got["samples"] > 10000


HEADER = ("t,roll,pitch,contact_yaw,contact_pitch,thrust,torque_roll,torque_pitch,torque_yaw,force_normal,"
          "force_lateral,force_vertical\n")


def rows(n):
    return "".join(f"{k * 0.001:f},0,0.48,0,0,15.5,0,0,0,7.2,0,0\n" for k in range(n))


# The bad logs of the program's suite (tests/cli/test_fit.cpp BadLogsExitWith2...): the file
# written, the program's arguments, the key named.
BAD_LOGS = [
    ("missing column", {"missing.csv": "t,roll,pitch\n0,0,0\n"}, "missing.csv", None, "contact_yaw"),
    ("time backwards", {"backwards.csv": HEADER + rows(100) + "0.05,0,0.48,0,0,15.5,0,0,0,7.2,0,0\n"}, "backwards.csv",
     None, "t"),
    ("nan", {"nan.csv": HEADER + rows(10) + "0.5,0,nan,0,0,15.5,0,0,0,7.2,0,0\n"}, "nan.csv", None, "pitch"),
    ("empty", {"empty.csv": ""}, "empty.csv", None, None),
    ("mapping column", {"ft.csv": "time,Fx\n0,1\n0.001,1\n",
                        "map.yaml": "streams:\n  sensor:\n    file: ft.csv\n    time: time\n    columns:\n      force_normal: Fz\n"},
     None, "map.yaml", "streams.sensor.columns.force_normal"),
]


@pytest.mark.parametrize("what, files, log, mapping, key", BAD_LOGS, ids=[c[0] for c in BAD_LOGS])
def test_a_bad_log_raises_the_programs_line(wallpush_exe, tmp_path, what, files, log, mapping, key):
    for name, text in files.items():
        (tmp_path / name).write_text(text)
    log = None if log is None else tmp_path / log
    mapping = None if mapping is None else tmp_path / mapping
    args = [log] if log else ["--map", mapping]
    out = run_cli(wallpush_exe, "fit", *args, "-o", tmp_path / "cli", "-q")
    assert out.returncode == 2, out.stderr
    with pytest.raises(wallpush.InputError) as e:
        wallpush.fit(log, map=mapping, out=tmp_path / "py")
    assert out.stderr == f"wallpush: error: {e.value}\n"
    if key is not None:
        assert e.value.key == key and e.value.line > 0
    assert not (tmp_path / "py").exists() and not (tmp_path / "cli").exists()


@pytest.mark.parametrize("args, call, key", [
    (["--model", "exact"], {"model": "exact"}, "--model"),
    (["--fix", "inertia_nothing=1"], {"fix": "inertia_nothing=1"}, "--fix"),
    (["--map", "{log}.yaml"], {"map": "{log}.yaml"}, "LOG"),  # both a log and a mapping
])
def test_a_bad_option_raises_the_programs_line(wallpush_exe, logs, tmp_path, args, call, key):
    log = str(logs / "log.csv")
    args = [a.format(log=log) for a in args]
    call = {k: v.format(log=log) for k, v in call.items()}
    out = run_cli(wallpush_exe, "fit", log, "-o", tmp_path / "cli", "-q", *args)
    assert out.returncode == 2, out.stderr
    with pytest.raises(wallpush.InputError) as e:
        wallpush.fit(log, **call)
    assert out.stderr == f"wallpush: error: {e.value}\n"
    assert e.value.key.startswith(key)


def test_options_the_program_does_not_have_or_bad_values_name_the_option(logs, tmp_path):
    log = logs / "log.csv"
    for call, key in [({"quiet": True}, "--quiet"), ({"verbose": 1}, "--verbose"), ({"smoothing": -0.1}, "--smoothing"),
                      ({"smoothing": "wide"}, "--smoothing"), ({"slip_threshold": 0.0}, "--slip-threshold"),
                      ({"max_memory": -5}, "--max-memory"), ({"fix": 3}, "--fix"),
                      ({"discretisation": "rk4"}, "--discretisation"), ({"discretisation": 1}, "--discretisation")]:
        with pytest.raises(wallpush.InputError) as e:
            wallpush.fit(log, out=tmp_path / "never", **call)
        assert e.value.key == key, call
        assert not (tmp_path / "never").exists()


def test_run_writes_the_programs_lab_log(wallpush_exe, logs, tmp_path):
    sc = SCENARIOS / "identification-rigid.yaml"
    wallpush.run(sc, sets={"duration": float(LOG_SECONDS)}, lab_log=tmp_path / "log.csv")
    assert (tmp_path / "log.csv").read_bytes() == (logs / "log.csv").read_bytes()
    wallpush.run(sc, sets={"duration": float(LOG_SECONDS)}, lab_log=(tmp_path / "lab" / "log.yaml", logs / "sensors.yaml"))
    for name in ("log.yaml", "log_sensor.csv", "log_mocap.csv", "log_fc.csv"):
        assert (tmp_path / "lab" / name).read_bytes() == (logs / "lab" / name).read_bytes(), name


def test_a_lab_log_without_rows_at_the_sensor_rate_is_refused(wallpush_exe, tmp_path):
    # The program's FitCli.LabLogNeedsRowsAtTheSensorRate: exit 2 naming --lab-log, no file.
    sc = SCENARIOS / "identification-rigid.yaml"
    out = run_cli(wallpush_exe, "run", sc, "--set", "duration=2", "--set", "output.rate=100", "-o", tmp_path / "run", "-q",
                  "--lab-log", tmp_path / "cli.csv")
    assert out.returncode == 2
    with pytest.raises(wallpush.InputError) as e:
        wallpush.run(sc, sets={"duration": 2.0}, output_rate=100, lab_log=tmp_path / "py.csv")
    assert e.value.key == "--lab-log"
    assert out.stderr == f"wallpush: error: {e.value}\n".replace(str(tmp_path / "py.csv"), str(tmp_path / "cli.csv"))
    assert not (tmp_path / "py.csv").exists() and not (tmp_path / "cli.csv").exists()
