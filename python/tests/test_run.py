"""wallpush.run, load_scenario and __version__ against the program: the same summary.json, the
same timeseries.csv numbers, the same version; dict scenarios; threads."""

import threading

import numpy as np
import pytest

import wallpush
from conftest import SCENARIOS, read_cli_outputs, run_cli, without_timing


def test_version_is_the_programs(wallpush_exe):
    out = run_cli(wallpush_exe, "--version")
    assert out.returncode == 0
    assert wallpush.__version__ == out.stdout.strip()


@pytest.mark.parametrize("scenario, sets", [
    ("report-contact-pitch.yaml", ["duration=3"]),        # rigid, disturbance
    ("spring-force-ramp.yaml", ["duration=2"]),           # spring2d, disturbance, plant columns
    ("report-contact-pitch.yaml", ["duration=1", "plant=multibody"]),  # multibody, plant columns
])
def test_run_equals_the_programs_files(wallpush_exe, tmp_path, scenario, sets):
    path = SCENARIOS / scenario
    args = ["run", path, "-o", tmp_path / "out", "--seed", 5, "--no-plots", "-q"]
    for s in sets:
        args += ["--set", s]
    out = run_cli(wallpush_exe, *args)
    assert out.returncode == 0, out.stderr
    summary, series = read_cli_outputs(tmp_path / "out")

    r = wallpush.run(path, seed=5, sets=sets)
    assert without_timing(r.summary) == without_timing(summary)
    assert list(r.timeseries) == list(series)
    for name, column in series.items():
        assert r.timeseries[name].dtype == np.float64 and r.timeseries[name].ndim == 1
        np.testing.assert_array_equal(r.timeseries[name], column, err_msg=name)
    assert len(series["t"]) > 100


def test_output_rate_and_pandas():
    r = wallpush.run(SCENARIOS / "report-step-response.yaml", output_rate=50, sets={"duration": 2.0})
    t = r.timeseries["t"]
    np.testing.assert_allclose(np.diff(t), 0.02, rtol=0, atol=1e-12)
    assert t[-1] == pytest.approx(2.0, abs=1e-12)
    df = r.to_pandas()
    assert list(df.columns) == list(r.timeseries)
    np.testing.assert_array_equal(df["contact_yaw"].to_numpy(), r.timeseries["contact_yaw"])
    assert not wallpush.run(SCENARIOS / "report-step-response.yaml", output_rate=0, sets=["duration=1"]).timeseries


def test_load_scenario_and_dict_runs():
    path = SCENARIOS / "report-contact-pitch.yaml"
    d = wallpush.load_scenario(path, sets=["duration=2"])
    assert d["duration"] == 2 and d["controller"]["rate"] == 50 and d["vehicle"] == "report"
    assert d["disturbance"] == {"power_dbw": 20}
    from_file = wallpush.run(path, sets=["duration=2"])
    from_dict = wallpush.run(d)
    assert without_timing(from_dict.summary) == without_timing(from_file.summary)
    for name, column in from_file.timeseries.items():
        np.testing.assert_array_equal(from_dict.timeseries[name], column, err_msg=name)
    # A float given in Python reaches the parser as the same double.
    d["setpoints"]["force"] = 0.1 + 0.2
    assert wallpush.load_scenario(d)["setpoints"]["force"] == 0.1 + 0.2


def test_runs_in_threads_equal_the_sequential_runs():
    path = SCENARIOS / "report-contact-pitch.yaml"
    seeds = [1, 2, 3, 4]
    expected = {s: wallpush.run(path, seed=s, sets=["duration=2"]) for s in seeds}
    got = {}

    def work(seed):
        got[seed] = wallpush.run(path, seed=seed, sets=["duration=2"])

    threads = [threading.Thread(target=work, args=(s,)) for s in seeds]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for s in seeds:
        assert without_timing(got[s].summary) == without_timing(expected[s].summary)
        np.testing.assert_array_equal(got[s].timeseries["contact_yaw"], expected[s].timeseries["contact_yaw"])
    # Different seeds, different noise: the comparison above can fail.
    assert not np.array_equal(expected[1].timeseries["contact_yaw"], expected[2].timeseries["contact_yaw"])



def test_a_time_series_beyond_the_memory_is_refused_before_the_run():
    with pytest.raises(wallpush.InputError) as e:
        wallpush.run(SCENARIOS / "report-step-response.yaml", output_rate=1000, sets=["duration=1e7"])
    assert e.value.key == "output.rate"
    assert "1e+10 rows" in e.value.problem or "10000000001 rows" in e.value.problem
    assert "of memory" in str(e.value)
