"""wallpush.design against `wallpush design --json`: the same numbers, the same errors."""

import json

import numpy as np
import pytest

import wallpush
from conftest import SCENARIOS, run_cli

MATRICES = ("A", "B", "Q", "R", "K", "N")


def assert_same_design(d, cli):
    assert set(d) == set(cli)
    for key in MATRICES:
        assert d[key].dtype == np.float64
        np.testing.assert_array_equal(d[key], np.array(cli[key]), err_msg=key)
    np.testing.assert_array_equal(d["closed_loop_poles"].real, [p[0] for p in cli["closed_loop_poles"]])
    np.testing.assert_array_equal(d["closed_loop_poles"].imag, [p[1] for p in cli["closed_loop_poles"]])
    for key in set(cli) - set(MATRICES) - {"closed_loop_poles"}:
        assert d[key] == cli[key], key


@pytest.mark.parametrize("kwargs, args", [
    ({}, []),
    ({"force_range": (3, 10), "Q": [2, 0.1, 1, 0], "R": np.diag([1.0, 4.0])},
     ["--force-range", 3, 10, "--Q", 2, 0.1, 1, 0, "--R", 1, 4]),
    ({"model": "multibody"}, ["--model", "multibody"]),
])
def test_design_equals_the_programs_json(wallpush_exe, kwargs, args):
    out = run_cli(wallpush_exe, "design", "--json", *args)
    assert out.returncode == 0, out.stderr
    d = wallpush.design(**kwargs)
    assert_same_design(d, json.loads(out.stdout))
    assert d["K"].shape == (2, 4)
    if not kwargs:
        assert d["theta_bar"] == pytest.approx(0.48702, abs=1e-5)  # the report's (README)


def test_design_of_a_vehicle_file_and_of_a_dict(wallpush_exe, tmp_path):
    path = tmp_path / "heavy.yaml"
    path.write_text("name: heavy\nmass: 1.7\n")
    out = run_cli(wallpush_exe, "design", "--json", "--vehicle", path)
    assert out.returncode == 0, out.stderr
    assert_same_design(wallpush.design(vehicle=path), json.loads(out.stdout))
    from_dict = wallpush.design(vehicle={"name": "heavy", "mass": 1.7})
    assert_same_design(from_dict, json.loads(out.stdout))
    assert from_dict["theta_bar"] != wallpush.design()["theta_bar"]


@pytest.mark.parametrize("kwargs, args", [
    ({"force_range": (5, 2)}, ["--force-range", 5, 2]),
    ({"Q": [1, -1, 1, 0]}, ["--Q", 1, -1, 1, 0]),
    ({"R": [1, 0]}, ["--R", 1, 0]),
    ({"model": "exact"}, ["--model", "exact"]),
])
def test_design_errors_are_the_programs(wallpush_exe, kwargs, args):
    out = run_cli(wallpush_exe, "design", "--json", *args)
    assert out.returncode == 2
    with pytest.raises(wallpush.InputError) as e:
        wallpush.design(**kwargs)
    assert out.stderr == f"wallpush: error: {e.value}\n"
    with pytest.raises(ValueError, match="diagonal"):
        wallpush.design(Q=np.ones((4, 4)))
