"""Shared fixtures of the Python package's tests: the program to compare with and the scenarios.

ctest runs them with the build's package first on PYTHONPATH and WALLPUSH_EXE naming the built
`wallpush` program (python/CMakeLists.txt)."""

import csv
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

#: The source tree (scenarios/).
SOURCE_DIR = pathlib.Path(os.environ.get("WALLPUSH_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
SCENARIOS = SOURCE_DIR / "scenarios"


@pytest.fixture(scope="session")
def wallpush_exe():
    """The built `wallpush` program (WALLPUSH_EXE), or skip when it is not given."""
    exe = os.environ.get("WALLPUSH_EXE")
    if not exe or not os.access(exe, os.X_OK):
        pytest.skip("WALLPUSH_EXE does not name the built wallpush program (run through ctest)")
    return exe


def run_cli(exe, *args):
    """Runs the program with an argument vector (no shell); returns the CompletedProcess."""
    return subprocess.run([exe, *map(str, args)], capture_output=True, text=True, timeout=600)


def read_cli_outputs(folder):
    """summary.json as a dict and timeseries.csv as {column: float64 array} from a run's folder."""
    folder = pathlib.Path(folder)
    summary = json.loads((folder / "summary.json").read_text())
    with open(folder / "timeseries.csv", newline="") as f:
        rows = list(csv.reader(f))
    names, values = rows[0], np.array(rows[1:], dtype=np.float64)
    return summary, {n: values[:, i] for i, n in enumerate(names)}


#: summary.json entries that measure the machine, not the run.
TIMING_KEYS = ("wall_time_s", "steps_per_second")


def without_timing(summary):
    """The summary without its wall-clock entries."""
    return {k: v for k, v in summary.items() if k not in TIMING_KEYS}
