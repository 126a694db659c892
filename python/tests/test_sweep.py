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

# tests/cli/test_sweep.cpp's small rigid-plant sweep: a grid (4 forces x 2 controller rates, 5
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


# The bad sweep files of the program's suite (tests/cli/test_sweep.cpp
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


# The program's options as keyword arguments (`wallpush sweep --help`): out (-o), shard
# (--shard), resume (--resume), lockstep (--no-lockstep), plots (--no-plots), max_memory
# (--max-memory); each against the program's files, byte for byte.
RESULTS = ("runs.csv", "points.csv", "boundary.csv")


def assert_same_results(a, b):
    """Two results folders hold the same runs.csv, points.csv and boundary.csv and, where both
    have them, the same map data and gnuplot script, byte for byte, and the same sweep.json but
    for the timings, the thread count, the lock-step flag and (a merge) the shard counts."""
    for name in RESULTS:
        assert (a / name).read_bytes() == (b / name).read_bytes(), name
    for f in a.iterdir():
        if f.suffix in (".dat", ".gp") and (b / f.name).exists():
            assert f.read_bytes() == (b / f.name).read_bytes(), f.name
    ja, jb = (json.loads((f / "sweep.json").read_text()) for f in (a, b))
    for j in (ja, jb):
        for key in (*TIMING, "lockstep", "shards", "merged_from"):
            j.pop(key, None)
    assert ja == jb


def test_out_writes_the_programs_files(wallpush_exe, tmp_path, sweep_file):
    out = run_cli(wallpush_exe, "sweep", sweep_file, "-o", tmp_path / "cli", "--jobs", "1", "-q")
    assert out.returncode == 0, out.stderr
    got = wallpush.sweep(sweep_file, jobs=2, out=tmp_path / "py")
    # The same files (the maps when gnuplot is there: plots default on with out=, as the program's).
    assert sorted(p.name for p in (tmp_path / "py").iterdir()) == sorted(p.name for p in (tmp_path / "cli").iterdir())
    assert_same_results(tmp_path / "py", tmp_path / "cli")
    # What it returns is read_sweep of that folder.
    for name in TABLES:
        pd.testing.assert_frame_equal(got[name], wallpush.read_sweep(tmp_path / "py")[name], check_exact=True)
    # plots=False is --no-plots: no map; the program's --no-plots folder has the same files.
    wallpush.sweep(sweep_file, out=tmp_path / "bare", plots=False)
    out = run_cli(wallpush_exe, "sweep", sweep_file, "-o", tmp_path / "cli_bare", "--no-plots", "-q")
    assert out.returncode == 0, out.stderr
    names = sorted(p.name for p in (tmp_path / "bare").iterdir())
    assert names == sorted(p.name for p in (tmp_path / "cli_bare").iterdir())
    assert not any(n.endswith(".png") for n in names)
    assert_same_results(tmp_path / "bare", tmp_path / "py")


def test_no_lockstep_gives_the_same_files_byte_for_byte(wallpush_exe, tmp_path, sweep_file):
    wallpush.sweep(sweep_file, out=tmp_path / "lockstep", plots=False)
    wallpush.sweep(sweep_file, out=tmp_path / "scalar", plots=False, lockstep=False)
    assert_same_results(tmp_path / "scalar", tmp_path / "lockstep")
    timing = [json.loads((tmp_path / f / "sweep.json").read_text())["lockstep"] for f in ("lockstep", "scalar")]
    assert timing == [True, False]  # the option reached the engine
    out = run_cli(wallpush_exe, "sweep", sweep_file, "-o", tmp_path / "cli", "--no-lockstep", "--no-plots", "-q")
    assert out.returncode == 0, out.stderr
    assert_same_results(tmp_path / "scalar", tmp_path / "cli")
    assert json.loads((tmp_path / "cli" / "sweep.json").read_text())["lockstep"] is False


def test_shards_merged_equal_the_whole_and_the_programs_shards(wallpush_exe, tmp_path, sweep_file):
    whole = wallpush.sweep(sweep_file, out=tmp_path / "whole", plots=False)
    parts = [wallpush.sweep(sweep_file, out=tmp_path / f"part{i}", shard=s, jobs=1)
             for i, s in enumerate(["0/2", (1, 2)])]
    assert [(p["shard"], p["shards"], p["complete"]) for p in parts] == [(0, 2, True), (1, 2, True)]
    assert 0 < parts[0]["runs"] < len(whole["runs"]) and parts[0]["runs"] + parts[1]["runs"] == len(whole["runs"])
    assert not (tmp_path / "part0" / "runs.csv").exists()  # a shard leaves blocks, no results
    merged = wallpush.merge([tmp_path / "part0", tmp_path / "part1"], out=tmp_path / "merged", plots=False)
    assert_same_results(tmp_path / "merged", tmp_path / "whole")
    for name in TABLES:
        pd.testing.assert_frame_equal(merged[name], whole[name], check_exact=True)
    # The program's shard 1/2 writes the same blocks, and its merge of the Python parts the same files.
    out = run_cli(wallpush_exe, "sweep", sweep_file, "-o", tmp_path / "cli1", "--shard", "1/2", "-q")
    assert out.returncode == 0, out.stderr
    blocks = sorted(p.name for p in (tmp_path / "part1" / "blocks").iterdir())
    assert blocks and blocks == sorted(p.name for p in (tmp_path / "cli1" / "blocks").iterdir())
    for b in blocks:
        assert (tmp_path / "part1" / "blocks" / b).read_bytes() == (tmp_path / "cli1" / "blocks" / b).read_bytes(), b
    out = run_cli(wallpush_exe, "merge", tmp_path / "part0", tmp_path / "part1", "-o", tmp_path / "cli_merged",
                  "--no-plots", "-q")
    assert out.returncode == 0, out.stderr
    assert_same_results(tmp_path / "merged", tmp_path / "cli_merged")


def test_resume_runs_only_the_missing_blocks(tmp_path, sweep_file):
    first = wallpush.sweep(sweep_file, out=tmp_path / "p", shard="0/2")
    assert first["runs_run"] == first["runs"] > 0
    before = {p.name: p.read_bytes() for p in (tmp_path / "p" / "blocks").iterdir()}
    again = wallpush.sweep(sweep_file, out=tmp_path / "p", shard="0/2", resume=True)
    assert (again["runs"], again["runs_run"]) == (first["runs"], 0)  # every block read back
    assert {p.name: p.read_bytes() for p in (tmp_path / "p" / "blocks").iterdir()} == before
    # One block gone: resume runs that point only, and writes the same block.
    gone = sorted(before)[0]
    (tmp_path / "p" / "blocks" / gone).unlink()
    third = wallpush.sweep(sweep_file, out=tmp_path / "p", shard="0/2", resume=True)
    assert 0 < third["runs_run"] < first["runs"] and third["runs"] == first["runs"]
    assert (tmp_path / "p" / "blocks" / gone).read_bytes() == before[gone]
    # Without resume everything runs again.
    assert wallpush.sweep(sweep_file, out=tmp_path / "p", shard="0/2")["runs_run"] == first["runs"]


def test_bad_options_raise_the_programs_line(wallpush_exe, tmp_path, sweep_file):
    out = run_cli(wallpush_exe, "sweep", sweep_file, "-o", tmp_path / "o", "--max-memory", "1000", "-q")
    assert out.returncode == 2, out.stderr
    with pytest.raises(wallpush.InputError) as e:
        wallpush.sweep(sweep_file, out=tmp_path / "py", max_memory=1000)
    assert out.stderr == f"wallpush: error: {e.value}\n"
    assert not (tmp_path / "py").exists() and not (tmp_path / "o").exists()  # refused before anything is made
    for shard in ["1/2x", "2", (0, 2, 1), (True, 2)]:
        with pytest.raises(wallpush.InputError) as e:
            wallpush.sweep(sweep_file, out=tmp_path / "py", shard=shard)
        assert e.value.key == "--shard" and "I/N" in str(e.value), shard
    with pytest.raises(wallpush.InputError) as e:
        wallpush.sweep(sweep_file, out=tmp_path / "py", shard="2/2")
    assert e.value.key == "--shard" and "out of range 0..1" in str(e.value)
    with pytest.raises(wallpush.InputError) as e:
        wallpush.sweep(sweep_file, shard="0/2")  # a temporary folder would lose the shard
    assert e.value.key == "--shard"
    with pytest.raises(wallpush.InputError) as e:
        wallpush.sweep(sweep_file, resume=True)
    assert e.value.key == "--resume"
    with pytest.raises(wallpush.InputError) as e:
        wallpush.sweep(sweep_file, max_memory=-1)
    assert e.value.key == "--max-memory"
