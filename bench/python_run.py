"""bench/python_run.py: the cost of wallpush.run (Python) against `wallpush run` (the program), and
of a Python controller against the built-in one (the goals: `run` within 10 % of the program; a 60 s
run with a Python controller at 50 Hz at most 2x the built-in run). Not part of CI; prints one
line a case.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_run.py build/app/wallpush [REPEATS]

Part 1, `run` against the program: for report-step-response over 100 s of simulated time
(100 000 plant steps at 1 kHz), with rows at 100 Hz and without rows, the best of REPEATS (5) of
the program's whole process (start, parse, run, CSV and summary.json, exit), wallpush.run's call
(parse, run, the columns as NumPy arrays), and the loop's own steps_per_second of each summary (1/s).

Part 2, controllers: report-step-response over 60 s (60 000 steps of 1 ms, the controller at
50 Hz: 3001 updates), with its rows at 200 Hz and without rows, the best and the median of
REPEATS (at least 5) of wallpush.run's call with (a) the built-in contact controller (the
scenario's), (b) a Python controller wrapping a ContactController (calls its update), (c) the
contact law in pure Python (tests/test_controller.py's PythonContact) and (d) a Python controller
returning made Commands one after another (class Replay); then the ratios to (a) and the cost
per update, (X - a) / 3001, in microseconds. (d) - (a), less (d)'s own Python, is the binding's
cost per call (the GIL, the call, y, sp and the Command); the interpreter's cost of (c)'s law
itself is measured apart, by calling its update 3001 times from Python with one Measurement and
one Setpoints (no run, no binding in between). Figures: bench/README.md.
"""

import json
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

import wallpush

ROOT = pathlib.Path(__file__).resolve().parents[1]
SCENARIO = ROOT / "scenarios" / "report-step-response.yaml"
sys.path.insert(0, str(ROOT / "python" / "tests"))  # the tests' controllers, not a copy of them
from test_controller import PythonContact, Wrapping  # noqa: E402


def run_against_program(exe, repeats):
    """Part 1: the program's process and wallpush.run's call, best of `repeats`."""
    for duration, rate in [(100, 100), (100, 0)]:
        sets = [f"duration={duration}", f"output.rate={rate}"]
        cli, py, cli_sps, py_sps = [], [], [], []
        for _ in range(repeats):
            with tempfile.TemporaryDirectory() as d:
                args = [exe, "run", str(SCENARIO), "-o", f"{d}/o", "--no-plots", "-q"]
                for s in sets:
                    args += ["--set", s]
                t = time.perf_counter()
                subprocess.run(args, check=True)
                cli.append(time.perf_counter() - t)
                cli_sps.append(json.loads(pathlib.Path(d, "o", "summary.json").read_text())["steps_per_second"])
            t = time.perf_counter()
            r = wallpush.run(SCENARIO, sets=sets)
            py.append(time.perf_counter() - t)
            py_sps.append(r.summary["steps_per_second"])
        print(f"{duration} s at output.rate {rate} Hz: program {1e3 * min(cli):.1f} ms, wallpush.run {1e3 * min(py):.1f} ms; "
              f"loop {max(cli_sps):.3g} and {max(py_sps):.3g} steps/s")


class Replay(wallpush.Controller):
    """(d): returns made Commands, one after another (the built-in's of the same run, recorded
    once), so that a run costs the binding's per-call cost and nothing of a law, while the plant
    does the same work as in (a). (A constant Command does not do: the rigid plant then falls
    past divergence_angle within 1 to 44 s, whatever the thrust, and the run stops early.)"""

    def __init__(self, commands):
        super().__init__()
        self.period = 0.02  # s, the scenario's 50 Hz
        self.commands = commands
        self.next = iter(commands)

    def reset(self):
        self.next = iter(self.commands)

    def update(self, t, y, sp):
        return next(self.next)


def recorded_commands(sets):
    """The built-in contact controller's Commands over a run of the scenario with `sets`."""
    w = Wrapping(wallpush.ContactController(SCENARIO, sets))
    commands = []
    w.update = lambda t, y, sp: commands.append(w.inner.update(t, y, sp)) or commands[-1]
    wallpush.run(SCENARIO, sets=sets, controller=w)
    return commands


def controllers(repeats, duration=60):
    """Part 2: the four controllers, best and median of `repeats` runs each, interleaved."""
    updates = int(round(duration * 50)) + 1  # 50 Hz, and the final row's update
    for rate in (200, 0):
        sets = [f"duration={duration}", f"output.rate={rate}"]
        contact = lambda: wallpush.ContactController(SCENARIO, sets)  # noqa: E731
        cases = {"a built-in": None, "b wraps built-in": Wrapping(contact()), "c law in Python": PythonContact(contact()),
                 "d replays Commands": Replay(recorded_commands(sets))}
        times = {k: [] for k in cases}
        for _ in range(repeats):
            for name, c in cases.items():
                t = time.perf_counter()
                wallpush.run(SCENARIO, sets=sets, controller=c)
                times[name].append(time.perf_counter() - t)
        a_best, a_med = min(times["a built-in"]), statistics.median(times["a built-in"])
        print(f"60 s, 60 000 steps, {updates} updates at 50 Hz, output.rate {rate} Hz (best / median of {repeats}):")
        for name, ts in times.items():
            best, med = min(ts), statistics.median(ts)
            extra = "" if name.startswith("a") else (
                f"  ratio to (a) {best / a_best:.2f} / {med / a_med:.2f}, "
                f"{1e6 * (best - a_best) / updates:.2f} / {1e6 * (med - a_med) / updates:.2f} us per update")
            print(f"  ({name}) {1e3 * best:7.2f} / {1e3 * med:7.2f} ms{extra}")
    # The interpreter's own cost of the update methods, without a run or the binding around them.
    y, sp = wallpush.Measurement(), wallpush.Setpoints()
    sp.force, sp.altitude = 7.27, 0.0
    replay = Replay(recorded_commands([f"duration={duration}"]))
    for name, c in [("c law in Python", PythonContact(wallpush.ContactController(SCENARIO))), ("d replay", replay)]:
        ts = []
        for _ in range(repeats):
            c.reset()
            t = time.perf_counter()
            for i in range(updates):
                c.update(0.02 * i, y, sp)
            ts.append(time.perf_counter() - t)
        print(f"  ({name}) its update called from Python: {1e6 * min(ts) / updates:.2f} / "
              f"{1e6 * statistics.median(ts) / updates:.2f} us a call (best / median)")


def main(exe, repeats=5):
    run_against_program(exe, repeats)
    controllers(max(repeats, 5))


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 5)
