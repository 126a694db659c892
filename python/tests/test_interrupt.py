"""Ctrl-C: SIGINT stops a long run promptly with KeyboardInterrupt (the loop polls the core's
interrupt request, as the program's handler makes it do), with and without a Python controller."""

import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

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
