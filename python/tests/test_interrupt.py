"""Ctrl-C: SIGINT stops a long run promptly with KeyboardInterrupt (the loop polls the core's
interrupt request, as the program's handler makes it do), with and without a Python controller."""

import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

import wallpush

from conftest import SCENARIOS

# A child that starts a run of 10^6 s of simulated time (hours of wall time) and says when it has begun; it prints how far the
# run got in simulated time when interrupted.
CHILD = textwrap.dedent("""
    import sys, time
    import wallpush
    python_controller = sys.argv[2] == "python"

    class Started(wallpush.Controller):
        def __init__(self):
            super().__init__()
            self.inner = wallpush.ContactController(sys.argv[1])
            self.period = self.inner.period
            self.last_t = 0.0
        def update(self, t, y, sp):
            first = self.last_t == 0.0 and t > 0
            self.last_t = t
            if first:
                print("started", flush=True)
            return self.inner.update(t, y, sp)

    c = Started() if python_controller else None
    if not python_controller:
        print("started", flush=True)
    try:
        wallpush.run(sys.argv[1], controller=c, output_rate=0, sets=["duration=1e6"])
        print("completed", flush=True)
    except KeyboardInterrupt:
        print("interrupted", c.last_t if c else "", flush=True)
""")


@pytest.mark.parametrize("controller", ["builtin", "python"])
def test_sigint_stops_a_long_run(tmp_path, controller):
    script = tmp_path / "child.py"
    script.write_text(CHILD)
    child = subprocess.Popen([sys.executable, str(script), str(SCENARIOS / "report-step-response.yaml"), controller],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=os.environ.copy())
    try:
        assert child.stdout.readline().strip() == "started"
        if controller == "builtin":
            time.sleep(0.5)  # so the signal finds the run in the C++ loop, not before it
        child.send_signal(signal.SIGINT)
        out, err = child.communicate(timeout=120)  # the whole run would take hours
    finally:
        child.kill()
    assert child.returncode == 0, err
    words = out.split()
    assert words[0] == "interrupted", out + err
    if controller == "python":
        assert 0 < float(words[1]) < 1e6


# A child that runs a sweep of two points x 8 seeds of 10^6 s of simulated time each (days of
# wall time) into a folder, lock-step (the contact controller on the rigid plant: the SoA kernel)
# or through the scalar loop, and reports how it ended and what the folder holds.
SWEEP_CHILD = textwrap.dedent("""
    import json, os, sys
    import wallpush
    out, lockstep = sys.argv[1], sys.argv[2] == "lockstep"
    spec = {"name": "long", "scenario": {"duration": 1e6, "output": {"rate": 0}}, "seed": 1, "seeds": 8,
            "axes": [{"key": "setpoints.force", "values": [6, 8]}]}
    try:
        wallpush.sweep(spec, jobs=2, out=out, lockstep=lockstep)
        print("completed", flush=True)
    except KeyboardInterrupt as e:
        part = json.load(open(os.path.join(out, "part.json")))
        print("interrupted", part["complete"], sorted(os.listdir(out)), os.listdir(os.path.join(out, "blocks")),
              "resume" in " ".join(getattr(e, "__notes__", [])), flush=True)
""")


def interrupt_child(args, ready, settle, timeout=120):
    """Starts `args`, waits until ready() (an event: a file the call writes once it is under
    way), waits `settle` s more (so the signal finds the work in its loop, not before it), sends
    SIGINT and returns (returncode, stdout, stderr) once the child has ended, within `timeout` s."""
    child = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=os.environ.copy())
    try:
        deadline = time.monotonic() + timeout
        while not ready():
            assert child.poll() is None, child.communicate()
            assert time.monotonic() < deadline, "the call never started"
            time.sleep(0.05)
        time.sleep(settle)
        child.send_signal(signal.SIGINT)
        out, err = child.communicate(timeout=timeout)  # a generous bound: seconds, against hours
    finally:
        child.kill()
    return child.returncode, out, err


@pytest.mark.parametrize("path", ["lockstep", "scalar"])
def test_sigint_stops_a_long_sweep_leaving_no_results(tmp_path, path):
    script = tmp_path / "child.py"
    script.write_text(SWEEP_CHILD)
    out = tmp_path / "out"
    # part.json is written just before the workers start; 0.5 s later they are in their runs (the
    # kernel's batch or the scalar loop), which would take days: ending at all is the test.
    code, stdout, err = interrupt_child([sys.executable, str(script), str(out), path], lambda: (out / "part.json").exists(),
                                        settle=0.5)
    assert code == 0, err
    # Interrupted inside the engine (part.json is there, incomplete), no results, no block of a
    # cut-short run, and the note says how to continue.
    assert stdout.split("\n")[0] == "interrupted False ['blocks', 'part.json'] [] True", stdout + err


# A child that fits the multibody model to a long multibody log (a long Ceres solve and a
# block jackknife) into `out`, writing a vehicle file, and reports how it ended and what exists.
FIT_CHILD = textwrap.dedent("""
    import os, sys
    import wallpush
    log, out, vehicle = sys.argv[1:4]
    try:
        wallpush.fit(log, model="multibody", discretisation="euler", out=out, write_vehicle=vehicle, no_plots=True)
        print("completed", flush=True)
    except KeyboardInterrupt:
        leftovers = [n for n in os.listdir(os.path.dirname(out)) if n.startswith(("fit", "vehicle"))]
        print("interrupted", leftovers, flush=True)
""")


def test_sigint_stops_a_long_fit_leaving_no_files(tmp_path):
    # 200 s of the multibody plant at 1 kHz (65 MB): the multibody fit reads it in about 0.3 s,
    # then spends about 0.9 s in identification (Ceres on Kane's equations, the jackknife) before
    # it writes anything. Its temporary folder appears when the reading is done: the signal,
    # sent then, reaches the identification (the request stays set until the call returns: the
    # solver's callback or the jackknife sees it). Were the fit not stopped, it would run to its
    # end and publish `fit` and `vehicle.yaml` before Python's KeyboardInterrupt: the test fails.
    log = tmp_path / "log.csv"
    wallpush.run(SCENARIOS / "identification-rigid.yaml", lab_log=log,
                 sets=["plant=multibody", "duration=200"])
    script = tmp_path / "child.py"
    script.write_text(FIT_CHILD)
    out = tmp_path / "fit"
    code, stdout, err = interrupt_child(
        [sys.executable, str(script), str(log), str(out), str(tmp_path / "vehicle.yaml")],
        lambda: any(p.name.startswith("fit.tmp-") for p in tmp_path.iterdir()), settle=0)
    assert code == 0, err
    assert stdout.split("\n")[0] == "interrupted []", stdout + err  # no folder, no vehicle file, no temporary
