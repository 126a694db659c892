"""Paths inside the output folder a call replaces, refused up front as the program refuses them
(the core's refuse_inside_output, shared with `wallpush fit` and `wallpush merge`): a
`write_vehicle` inside fit's `out`, merge's parts inside its `out`. Each raises InputError with
the program's line and key, creates nothing and leaves an earlier result as it was. (`run`
writes no folder, so its `lab_log` has none to lie inside.)"""

import os

import pytest

import wallpush
from conftest import SCENARIOS, run_cli
from test_sweep import SWEEP

#: A three-stream lab log shipped with the scenarios (the program's own fit tests use it).
MAPPING = SCENARIOS / "identification-log" / "log.yaml"


def inside_line(path, out, command):
    """The program's exit-2 line for `path` inside the folder `out` (without "wallpush: error: ")."""
    return (f"'{path}' lies inside the output folder '{out}' (-o), which the {command} replaces when it completes: "
            "give a path outside that folder")


def contents(folder):
    """Every file below `folder` as {relative path: bytes}."""
    return {os.path.relpath(os.path.join(d, f), folder): open(os.path.join(d, f), "rb").read()
            for d, _, files in os.walk(folder) for f in files}


def test_fit_refuses_a_vehicle_file_inside_out(wallpush_exe, tmp_path):
    out, vehicle = tmp_path / "fit", tmp_path / "fit" / "v.yaml"
    args = ("fit", "--map", MAPPING, "-o", out, "--no-plots", "-q", "--write-vehicle", vehicle)
    with pytest.raises(wallpush.InputError) as e:
        wallpush.fit(None, map=MAPPING, out=out, no_plots=True, write_vehicle=vehicle)
    assert (e.value.file, e.value.line, e.value.key) == ("", 0, "--write-vehicle")
    assert str(e.value) == "key '--write-vehicle': " + inside_line(vehicle, out, "fit")
    cli = run_cli(wallpush_exe, *args)
    assert (cli.returncode, cli.stderr) == (2, f"wallpush: error: {e.value}\n")
    assert os.listdir(tmp_path) == []  # neither the folder nor a temporary one
    # Over an earlier result: refused before the fit, the result left byte for byte (else the
    # folder would be replaced and the vehicle file's rename fail: a RuntimeError).
    first = wallpush.fit(None, map=MAPPING, out=out, no_plots=True)
    before = contents(out)
    assert "fit.json" in before and first["converged"]
    os.symlink("fit", tmp_path / "link")  # the vehicle file reaching the folder by a link
    for v in (vehicle, out / "sub" / ".." / "v.yaml", out / "sub" / "v.yaml", tmp_path / "link" / "v.yaml", out):
        with pytest.raises(wallpush.InputError) as e:
            wallpush.fit(None, map=MAPPING, out=out, no_plots=True, write_vehicle=v)
        assert e.value.key == "--write-vehicle" and f"'{v}' " in str(e.value) and "(-o)" in str(e.value), v
        assert contents(out) == before, v
        assert sorted(os.listdir(tmp_path)) == ["fit", "link"], v
    # Outside the folder (a sibling whose name starts like it): the fit runs and writes both.
    outside = tmp_path / "fit.yaml"
    assert wallpush.fit(None, map=MAPPING, out=out, no_plots=True, write_vehicle=outside) == first
    assert outside.read_text().startswith("# Vehicle written by `wallpush fit`")


def test_merge_refuses_parts_inside_out_and_keeps_them(wallpush_exe, tmp_path):
    spec = tmp_path / "small.yaml"
    spec.write_text(SWEEP)
    out = tmp_path / "m"
    wallpush.sweep(spec, out=out, plots=False)
    parts = [out / f"part-{i}" for i in range(2)]
    for i, p in enumerate(parts):
        assert wallpush.sweep(spec, out=p, shard=(i, 2))["complete"]
    before = contents(out)
    assert before["runs.csv"].count(b"\n") > 40 and "part-1/part.json" in before
    with pytest.raises(wallpush.InputError) as e:
        wallpush.merge(parts, out=out, plots=False)
    assert (e.value.file, e.value.line, e.value.key) == ("", 0, "parts")
    assert str(e.value) == "key 'parts': " + inside_line(parts[0], out, "merge")
    cli = run_cli(wallpush_exe, "merge", *parts, "-o", out, "--no-plots", "-q")
    assert (cli.returncode, cli.stderr) == (2, f"wallpush: error: {e.value}\n")
    # The output folder itself as a part, and a part after one outside it.
    for given in ([out], [tmp_path / "elsewhere", parts[1]]):
        with pytest.raises(wallpush.InputError) as e:
            wallpush.merge(given, out=out, plots=False)
        assert e.value.key == "parts" and f"'{given[-1]}' " in str(e.value)
    assert contents(out) == before  # the parts kept (not deleted with OUT), the results unchanged
    assert sorted(os.listdir(tmp_path)) == ["m", "small.yaml"]
    # Moved out of it, the same parts merge onto it: the unsharded sweep's runs.
    for p in parts:
        p.rename(tmp_path / p.name)
    wallpush.merge([tmp_path / p.name for p in parts], out=out, plots=False)
    assert (out / "runs.csv").read_bytes() == before["runs.csv"]
    assert not parts[0].exists()
