#!/usr/bin/env python3
"""compare_outputs.py: runs every shipped scenario, sweep and identification fit (and the Python
package's run, sweep and fit results) with two builds of wallpush and compares their outputs
byte for byte, timing fields aside. Used to show that a change which must not move any result
(a refactor, a file move) leaves every output as it was.

    python3 .ci/compare_outputs.py BASE_BUILD NEW_BUILD [--work DIR] [--only NAME ...]
                                   [--base-scenarios DIR] [--ignore-keys KEY ...]

BASE_BUILD and NEW_BUILD are build folders (the program at app/wallpush or src/app/wallpush, the
Python package in python/). Compared per scenario: summary.json (without its wall-time fields)
and timeseries.csv; per sweep: runs.csv, points.csv, boundary.csv and sweep.json (without wall
times); per identification scenario: the lab log it writes and fit.json of the fit of it; the
shipped identification log's fit.json; the Python results as JSON. --base-scenarios: the
scenarios folder the base build reads (the base checkout's, when the scenario format changed:
each scenario is compared by name); --ignore-keys: JSON keys left out of the comparison (said
in the output). Prints one line per comparison and a closing 'N passed, N failed' line; exit 1
on any difference.
"""
import argparse
import filecmp
import json
import os
import pathlib
import shutil
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
SCENARIOS = ROOT / "scenarios"
# Sensor-model files and vehicles are inputs of other commands, not scenarios.
NOT_SCENARIOS = {"identification-sensors.yaml", "identification-real-formats.yaml"}
# Keys whose values are wall-clock measurements (seconds, rates), never compared.
TIMING_KEYS = {"wall_time", "wall_time_s", "elapsed", "elapsed_s", "runs_per_second", "steps_per_second",
               "run_steps_per_second", "wall_seconds", "cpu_seconds", "real_time_factor", "started", "finished"}


def program(build: pathlib.Path) -> pathlib.Path:
    for rel in ("app/wallpush", "src/app/wallpush"):
        if (build / rel).exists():
            return build / rel
    sys.exit(f"compare_outputs: no wallpush program in {build}")


IGNORED = set()


def strip_timing(value):
    if isinstance(value, dict):
        return {k: strip_timing(v) for k, v in value.items()
                if k not in TIMING_KEYS and k not in IGNORED and not k.endswith("_wall_s") and "wall_time" not in k}
    if isinstance(value, list):
        return [strip_timing(v) for v in value]
    return value


def same_json(a: pathlib.Path, b: pathlib.Path) -> bool:
    return strip_timing(json.loads(a.read_text())) == strip_timing(json.loads(b.read_text()))


def run(argv, **kw):
    """Runs argv (each side in its own folder, with the same relative paths, so that the paths
    written into outputs are the same)."""
    r = subprocess.run([str(a) for a in argv], capture_output=True, text=True, **kw)
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(map(str, argv))}: exit {r.returncode}: {r.stderr.strip()[-400:]}")
    return r


class Tally:
    def __init__(self):
        self.passed = 0
        self.failed = 0

    def check(self, what: str, ok: bool):
        print(f"{'same' if ok else 'DIFFERENT'}  {what}")
        if ok:
            self.passed += 1
        else:
            self.failed += 1


def compare_files(tally: Tally, label: str, a: pathlib.Path, b: pathlib.Path, names):
    for name in names:
        fa, fb = a / name, b / name
        if not fa.exists() and not fb.exists():
            continue
        if fa.exists() != fb.exists():
            tally.check(f"{label}/{name} (exists in one only)", False)
        elif name.endswith(".json"):
            tally.check(f"{label}/{name}", same_json(fa, fb))
        else:
            tally.check(f"{label}/{name}", filecmp.cmp(fa, fb, shallow=False))


def is_sweep(path: pathlib.Path) -> bool:
    text = path.read_text()
    return any(line.startswith(("axes:", "sweep:")) for line in text.splitlines())


PYTHON_PROBE = r"""
import json, sys, wallpush
root, work = sys.argv[1], sys.argv[2]
TIMING = %r
def clean(v):
    if isinstance(v, dict):
        return {k: clean(x) for k, x in v.items() if k not in TIMING and "wall_time" not in k}
    if isinstance(v, (list, tuple)):
        return [clean(x) for x in v]
    if hasattr(v, "tolist"):
        return clean(v.tolist())
    if hasattr(v, "to_dict"):
        return clean(v.to_dict(orient="list"))
    return repr(v) if isinstance(v, (float, complex)) else v
out = {}
r = wallpush.run(root + "/scenarios/report-step-response.yaml", sets={"duration": 3})
out["run"] = clean({"summary": r.summary, "timeseries": r.timeseries})
out["design"] = clean(wallpush.design())
out["sweep"] = clean(wallpush.sweep(root + "/scenarios/controller-rate.yaml", jobs=2))
wallpush.run(root + "/scenarios/identification-rigid.yaml", sets={"duration": 20}, lab_log=work + "/py-log.csv")
out["fit"] = clean(wallpush.fit(work + "/py-log.csv", discretisation="euler"))
print(json.dumps(out, sort_keys=True))
""" % sorted(TIMING_KEYS)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("base", type=pathlib.Path)
    ap.add_argument("new", type=pathlib.Path)
    ap.add_argument("--work", type=pathlib.Path, default=pathlib.Path("/tmp/wallpush-compare"))
    ap.add_argument("--only", nargs="*", help="scenario or sweep file names to compare (default: all)")
    ap.add_argument("--no-python", action="store_true")
    ap.add_argument("--base-scenarios", type=pathlib.Path, default=SCENARIOS)
    ap.add_argument("--ignore-keys", nargs="*", default=[])
    args = ap.parse_args()
    IGNORED.update(args.ignore_keys)
    if IGNORED:
        print(f"ignoring the JSON keys {sorted(IGNORED)}")
    # Each side runs in its own folder on its own copy of the scenarios, by the same relative
    # paths, so that the paths written into outputs (sweep.json, fit.json) are the same.
    scen = {"base": pathlib.Path("scenarios"), "new": pathlib.Path("scenarios")}
    sources = {"base": args.base_scenarios.resolve(), "new": SCENARIOS}
    exes = {"base": program(args.base.resolve()), "new": program(args.new.resolve())}
    shutil.rmtree(args.work, ignore_errors=True)
    for side in exes:
        (args.work / side).mkdir(parents=True)
        shutil.copytree(sources[side], args.work / side / "scenarios")
    tally = Tally()
    files = sorted(p for p in SCENARIOS.glob("*.yaml") if p.name not in NOT_SCENARIOS)
    if args.only:
        files = [p for p in files if p.name in args.only or p.stem in args.only]
    for path in files:
        label = path.stem
        dirs = {side: pathlib.Path(label) for side in exes}
        cwd = {side: args.work / side for side in exes}
        try:
            if is_sweep(path):
                for side, exe in exes.items():
                    run([exe, "sweep", scen[side] / path.name, "-o", dirs[side], "--no-plots", "-q", "-j", "2"],
                        cwd=cwd[side])
                compare_files(tally, label, cwd["base"] / label, cwd["new"] / label,
                              ["runs.csv", "points.csv", "boundary.csv", "sweep.json"])
                continue
            ident = label.startswith("identification-")
            for side, exe in exes.items():
                argv = [exe, "run", scen[side] / path.name, "-o", dirs[side] / "run", "--no-plots", "-q"]
                if ident:
                    argv += ["--lab-log", dirs[side] / "log.csv"]
                run(argv, cwd=cwd[side])
                if ident:
                    run([exe, "fit", dirs[side] / "log.csv", "--discretisation", "euler", "-o", dirs[side] / "fit",
                         "--no-plots", "-q"], cwd=cwd[side])
            a, b = cwd["base"] / label, cwd["new"] / label
            compare_files(tally, label, a / "run", b / "run", ["summary.json", "timeseries.csv"])
            if ident:
                compare_files(tally, label, a, b, ["log.csv"])
                compare_files(tally, label + "/fit", a / "fit", b / "fit", ["fit.json"])
        except RuntimeError as e:
            tally.check(f"{label}: {e}", False)
    if not args.only:
        # The real-layout lab log (three instrument files and their mapping) and its fit.
        rel = pathlib.Path("real-formats")
        dirs = {side: args.work / side / rel for side in exes}
        for side, exe in exes.items():
            run([exe, "run", scen[side] / "identification-rigid.yaml", "-o", rel / "run", "--no-plots", "-q",
                 "--lab-log", rel / "log" / "log.yaml", scen[side] / "identification-real-formats.yaml"],
                cwd=args.work / side)
            run([exe, "fit", "--map", rel / "log" / "log.yaml", "--discretisation", "euler", "-o",
                 rel / "fit", "--no-plots", "-q"], cwd=args.work / side)
        names = sorted(p.name for p in (dirs["base"] / "log").iterdir())
        compare_files(tally, "real-formats/log", dirs["base"] / "log", dirs["new"] / "log",
                      [n for n in names if n != "log.yaml"])
        compare_files(tally, "real-formats/fit", dirs["base"] / "fit", dirs["new"] / "fit", ["fit.json"])
        # The shipped identification log.
        dirs = {side: args.work / side / "identification-log" for side in exes}
        for side, exe in exes.items():
            run([exe, "fit", "--map", scen[side] / "identification-log" / "log.yaml", "-o", "identification-log",
                 "--no-plots", "-q"], cwd=args.work / side)
        compare_files(tally, "identification-log", dirs["base"], dirs["new"], ["fit.json"])
    if not args.no_python and not args.only:
        outs = {}
        for side, build in (("base", args.base), ("new", args.new)):
            env = dict(os.environ, PYTHONPATH=str((build / "python").resolve()), PYTHONDONTWRITEBYTECODE="1")
            wd = args.work / side
            outs[side] = run(["/usr/bin/python3", "-c", PYTHON_PROBE, ".", "."], env=env, cwd=wd).stdout
        tally.check("python: run, design, sweep results", outs["base"] == outs["new"])
    print(f"{tally.passed} passed, {tally.failed} failed")
    sys.exit(1 if tally.failed else 0)


if __name__ == "__main__":
    main()
