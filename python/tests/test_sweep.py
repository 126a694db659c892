"""wallpush.sweep against `wallpush sweep`: the same runs.csv, points.csv and boundary.csv
(every cell, exactly) and sweep.json (every key but the timings) for the same sweep file; the
same frames for any number of threads and for the sweep given as a dict; the program's exit-2
line for bad sweep files."""

import csv
import json

import numpy as np
import pandas as pd
import pytest

import wallpush
from conftest import run_cli

# tests/study/test_cli.cpp's small rigid-plant sweep: a grid (4 forces x 2 controller rates, 5
# seeds each, under the report's disturbance) and a boundary search on the force.
SWEEP = """name: small
scenario:
  duration: 1.0
  saturation: true
  disturbance: {power_dbw: 20}
  output: {rate: 0}
seed: 3
seeds: 5
axes:
  - {key: setpoints.force, from: 24, to: 34, steps: 4}
  - {key: controller.rate, values: [50, 25]}
boundary: {axis: setpoints.force, metric: p_saturated, threshold: 0.5, tolerance: 0.5}
"""

#: sweep.json entries that measure the machine or the thread count, not the sweep.
TIMING = ("wall_time_s", "runs_per_second", "run_steps_per_second", "jobs")
TABLES = ("runs", "points", "boundary_lines")


@pytest.fixture
def sweep_file(tmp_path):
    path = tmp_path / "small.yaml"
    path.write_text(SWEEP)
    return path


def cells(path):
    """A CSV's header and rows as the program wrote them (text)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def assert_table_is_the_csv(table, path):
    """Every cell of a frame is the CSV's text read as Python reads it (float() is exact), or
    the text itself (empty: NaN)."""
    header, rows = cells(path)
    assert list(table.columns) == header
    assert len(table) == len(rows) > 0
    for i, name in enumerate(header):
        column = table[name].to_numpy()
        for value, text in zip(column, (r[i] for r in rows)):
            if text == "":
                assert pd.isna(value), name
            else:
                try:
                    expected = float(text)
                except ValueError:
                    assert value == text, name
                else:
                    assert float(value) == expected, (name, text, value)


def test_sweep_equals_the_programs_files(wallpush_exe, tmp_path, sweep_file):
    out = run_cli(wallpush_exe, "sweep", sweep_file, "-o", tmp_path / "cli", "--jobs", "1", "--no-plots", "-q")
    assert out.returncode == 0, out.stderr
    got = wallpush.sweep(sweep_file, jobs=2)
    expected = json.loads((tmp_path / "cli" / "sweep.json").read_text())
    for key in expected:
        if key in ("runs", "points"):
            assert len(got[key]) == expected[key]
        elif key not in TIMING:
            assert got[key] == expected[key], key
    assert set(got) == set(expected) | {"boundary_lines"}
    for name, file in [("runs", "runs.csv"), ("points", "points.csv"), ("boundary_lines", "boundary.csv")]:
        assert_table_is_the_csv(got[name], tmp_path / "cli" / file)
    # read_sweep reads the program's folder into the same frames.
    cli = wallpush.read_sweep(tmp_path / "cli")
    for name in TABLES:
        pd.testing.assert_frame_equal(got[name], cli[name], check_exact=True)
    # Not vacuous: the seeds differ (the disturbance), and the map has both classes.
    runs = got["runs"]
    assert runs["max_abs_contact_yaw"].nunique() == len(runs)
    assert {"held", "saturated"} <= set(runs["outcome"])
    assert got["points"]["p_saturated"].min() < 0.5 < got["points"]["p_saturated"].max()


def test_the_same_frames_for_one_and_two_threads_and_for_a_dict(tmp_path, sweep_file):
    one = wallpush.sweep(sweep_file, jobs=1)
    two = wallpush.sweep(sweep_file, jobs=2)
    spec = {"name": "small", "scenario": {"duration": 1.0, "saturation": True, "disturbance": {"power_dbw": 20},
                                          "output": {"rate": 0}},
            "seed": 3, "seeds": 5,
            "axes": [{"key": "setpoints.force", "from": 24, "to": 34, "steps": 4},
                     {"key": "controller.rate", "values": [50, 25]}],
            "boundary": {"axis": "setpoints.force", "metric": "p_saturated", "threshold": 0.5, "tolerance": 0.5}}
    as_dict = wallpush.sweep(spec, jobs=2)
    for name in TABLES:
        assert one[name].to_csv(index=False) == two[name].to_csv(index=False), name  # byte for byte
        pd.testing.assert_frame_equal(one[name], two[name], check_exact=True)
        pd.testing.assert_frame_equal(one[name], as_dict[name], check_exact=True)
    assert (one["jobs"], two["jobs"]) == (1, 2)
    # Another seed gives other runs: the comparisons above can fail.
    other = wallpush.sweep(dict(spec, seed=4), jobs=2)
    assert not np.array_equal(other["runs"]["max_abs_contact_yaw"], one["runs"]["max_abs_contact_yaw"])


# The bad sweep files of the program's suite (tests/study/test_cli.cpp
# BadSweepFilesExitTwoWithOneClearLine) and a bad key: the file text, the key named.
BAD = [
    ("misspelt axis key", "scenario: {duration: 1}\naxes:\n  - {key: setpoints.forse, values: [1, 2]}\n", "axes[0].key"),
    ("empty range", "scenario: {duration: 1}\naxes:\n  - {key: setpoints.force, from: 2, to: 2, steps: 5}\n", None),
    ("no steps", "scenario: {duration: 1}\naxes:\n  - {key: setpoints.force, from: 2, to: 5, steps: 0}\n", None),
    ("empty values", "scenario: {duration: 1}\naxes:\n  - {key: setpoints.force, values: []}\n", None),
    ("no axes", "scenario: {duration: 1}\naxes: []\n", "axes"),
    ("unknown axis", "scenario: {duration: 1}\naxes:\n  - {key: nothing.here, values: [1]}\n", "axes[0].key"),
    ("boundary axis", "scenario: {duration: 1}\naxes:\n  - {key: setpoints.force, values: [1, 2]}\nboundary: {axis: seed}\n",
     "boundary.axis"),
    ("unknown key", "scenario: {duration: 1}\nseeds: 2\nrepeats: 3\naxes:\n  - {key: setpoints.force, values: [1, 2]}\n",
     "repeats"),
    ("bad scenario key", "scenario: {duration: 1, durration: 2}\naxes:\n  - {key: setpoints.force, values: [1, 2]}\n", None),
]


@pytest.mark.parametrize("what, text, key", BAD, ids=[c[0] for c in BAD])
def test_a_bad_sweep_file_raises_the_programs_line(wallpush_exe, tmp_path, what, text, key):
    path = tmp_path / "sweep.yaml"
    path.write_text(text)
    out = run_cli(wallpush_exe, "sweep", path, "-o", tmp_path / "o", "-q")
    assert out.returncode == 2, out.stderr
    with pytest.raises(wallpush.InputError) as e:
        wallpush.sweep(path)
    assert out.stderr == f"wallpush: error: {e.value}\n"
    if key is not None:
        assert e.value.key == key
        assert e.value.file == str(path) and e.value.line > 0
        assert str(e.value).startswith(f"{path}:{e.value.line}: key '{key}': ")


def test_a_bad_key_in_a_dict_names_the_key(tmp_path):
    spec = {"scenario": {"duration": 1}, "repeats": 3, "axes": [{"key": "setpoints.force", "values": [1, 2]}]}
    with pytest.raises(wallpush.InputError) as e:
        wallpush.sweep(spec)
    assert (e.value.file, e.value.line, e.value.key) == ("", 0, "repeats")
    with pytest.raises(wallpush.InputError) as e:
        wallpush.sweep(tmp_path / "missing.yaml")
    assert e.value.file == str(tmp_path / "missing.yaml")
    with pytest.raises(wallpush.InputError) as e:
        wallpush.sweep({"scenario": {"duration": 1}, "axes": [{"key": "setpoints.force", "values": [1]}]}, jobs=-1)
    assert e.value.key == "--jobs"
