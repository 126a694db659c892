"""The package's commands are the program's library calls: run(out=) writes the program's folder,
inspect gives `wallpush log inspect --json`, design(report_matrices=True) the report's eq. 24, and
an unknown keyword or an out-of-range value is refused with the program's line for the option."""

import json

import pytest

import wallpush

from conftest import SCENARIOS, SOURCE_DIR, run_cli, without_timing

#: Eq. 24 of the report (its printed gains K, from its printed, rounded A and B).
EQ24 = [[0.9888, 0.5503, 2.9306, 0.4204], [0.0667, 0.0275, 0.0870, 0.0076]]


def test_run_out_writes_the_programs_folder(wallpush_exe, tmp_path):
    scenario = SCENARIOS / "report-step-response.yaml"
    sets = ["duration=1", "output.rate=100"]
    r = wallpush.run(scenario, sets=sets, out=tmp_path / "py", plots=False)
    cli = run_cli(wallpush_exe, "run", scenario, "-o", tmp_path / "cli", "--no-plots", "-q",
                  *[a for s in sets for a in ("--set", s)])
    assert cli.returncode == 0, cli.stderr
    assert (tmp_path / "py" / "timeseries.csv").read_bytes() == (tmp_path / "cli" / "timeseries.csv").read_bytes()
    py_summary = json.loads((tmp_path / "py" / "summary.json").read_text())
    cli_summary = json.loads((tmp_path / "cli" / "summary.json").read_text())
    assert without_timing(py_summary) == without_timing(cli_summary)
    assert without_timing(r.summary) == without_timing(py_summary)
    assert len(r.timeseries["t"]) == 101  # 1 s at 100 Hz, t = 0 included


def test_run_without_out_writes_nothing(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    wallpush.run(SCENARIOS / "report-step-response.yaml", sets=["duration=0.2"])
    assert list(tmp_path.iterdir()) == []


def test_inspect_is_the_programs_json(wallpush_exe):
    log = SOURCE_DIR / "scenarios" / "identification-log" / "log_mocap.csv"
    mapping = SOURCE_DIR / "scenarios" / "identification-log" / "log.yaml"
    for args, kwargs in ((["log", "inspect", log, "--json"], {"file": log}),
                         (["log", "inspect", "--map", mapping, "--json"], {"map": mapping})):
        cli = run_cli(wallpush_exe, *args)
        assert cli.returncode == 0, cli.stderr
        assert wallpush.inspect(**kwargs) == json.loads(cli.stdout)
    with pytest.raises(wallpush.InputError) as e:
        wallpush.inspect(file=log, map=mapping)
    assert e.value.key == "FILE"


def test_design_report_matrices_give_eq24():
    d = wallpush.design(report_matrices=True)
    for i in range(2):
        for j in range(4):
            assert abs(d["K"][i, j] - EQ24[i][j]) < 2e-3, (i, j)
    with pytest.raises(wallpush.InputError) as e:
        wallpush.design(report_matrices=True, model="multibody")
    assert e.value.key == "--report-matrices"


def test_bad_options_are_the_programs_refusals(wallpush_exe, tmp_path):
    with pytest.raises(wallpush.InputError) as e:
        wallpush.fit(None, map=SOURCE_DIR / "scenarios" / "identification-log" / "log.yaml", smoothness=0.1)
    assert e.value.key == "--smoothness" and "slip_threshold" in e.value.problem
    with pytest.raises(wallpush.InputError) as e:
        wallpush.sweep(SCENARIOS / "slip-limit-force-friction.yaml", jobs=-1)
    cli = run_cli(wallpush_exe, "sweep", SCENARIOS / "slip-limit-force-friction.yaml", "--jobs", "-1", "-o", tmp_path / "s")
    assert cli.returncode == 2
    assert cli.stderr == f"wallpush: error: {e.value}\n"
    with pytest.raises(wallpush.InputError) as e:
        wallpush.run(SCENARIOS / "report-step-response.yaml", lab_log=["a.csv", "b.yaml", "c"])
    assert e.value.key == "--lab-log"
