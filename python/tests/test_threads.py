"""Runs in several Python threads proceed at the same time, and the C++ loop holds no GIL.

Neither test measures time: each is decided by an event that either happens or cannot happen.
- Two runs in two threads, each with a Python controller that waits at a shared barrier in its
  first update: the barrier opens only when both runs are inside their loops at once. Were runs
  serialised (a lock around the loop, or the GIL held between updates), the first run would wait
  for a second that cannot start: the barrier's timeout breaks it and the test fails.
- A run of 10^6 simulated seconds (hours of wall time) with the built-in controller, in a
  thread, is stopped by the main thread's Python code (SIGINT, repeated until the run ends);
  the same for a sweep of such runs.
  Were the GIL held by the loop, the main thread could execute no Python after the run began,
  the run would go on for hours and the child times out: the test fails. (In a child process,
  as test_interrupt.py, so pytest's own SIGINT handling is not involved.)
"""

import os
import subprocess
import sys
import textwrap
import threading

import pytest

import wallpush
from conftest import SCENARIOS

SCENARIO = SCENARIOS / "report-contact-pitch.yaml"


class Meeting(wallpush.Controller):
    """The scenario's contact controller, waiting at `barrier` in its first update."""

    def __init__(self, barrier):
        super().__init__()
        self.inner = wallpush.ContactController(SCENARIO)
        self.period = self.inner.period
        self.barrier = barrier
        self.met = False

    def update(self, t, y, sp):
        if not self.met:
            self.barrier.wait(timeout=60)  # BrokenBarrierError (ends the run, re-raised) if alone
            self.met = True
        return self.inner.update(t, y, sp)


def test_two_runs_in_two_threads_are_in_their_loops_at_once():
    barrier = threading.Barrier(2)
    controllers = [Meeting(barrier), Meeting(barrier)]
    results, errors = {}, {}

    def work(i):
        try:
            results[i] = wallpush.run(SCENARIO, seed=i + 1, controller=controllers[i], sets=["duration=2"])
        except BaseException as e:  # noqa: BLE001 (reported below)
            errors[i] = e

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors, errors
    assert all(c.met for c in controllers)
    for i in range(2):
        assert results[i].summary["stable"] and results[i].summary["controller"] == "Meeting"


CHILD = textwrap.dedent("""
    import signal, sys, threading, time
    import wallpush
    signal.signal(signal.SIGINT, lambda sig, frame: None)  # the main thread carries on
    outcome = []
    def work():
        try:
            if sys.argv[2] == "run":
                wallpush.run(sys.argv[1], output_rate=0, sets=["duration=1e6"])
            else:  # a sweep of two such runs (spring plant: the scalar loop, which polls the interrupt)
                wallpush.sweep({"scenario": sys.argv[1], "seeds": 2, "axes": [{"key": "duration", "values": [1e6]}]})
            outcome.append("completed")
        except KeyboardInterrupt:
            outcome.append("interrupted")
    t = threading.Thread(target=work)
    t.start()
    signals = 0
    while t.is_alive():  # Python in the main thread while the other thread is in the loop
        signal.raise_signal(signal.SIGINT)  # stops the run once it is in the loop
        signals += 1
        time.sleep(0.05)
    t.join()
    print(outcome[0], signals, flush=True)
""")

@pytest.mark.parametrize("call", ["run", "sweep"])
def test_the_main_thread_runs_python_while_a_run_is_in_the_loop(tmp_path, call):
    script = tmp_path / "child.py"
    script.write_text(CHILD)
    # The sweep on the spring plant: a rigid point's repeats would run in the lock-step kernel,
    # which does not poll the interrupt request (the sweep stops after the batch).
    scenario = SCENARIO if call == "run" else SCENARIOS / "spring-step-response.yaml"
    out = subprocess.run([sys.executable, str(script), str(scenario), call], capture_output=True, text=True,
                         timeout=300, env=os.environ.copy())
    assert out.returncode == 0, out.stderr
    words = out.stdout.split()
    assert words[0] == "interrupted", out.stdout + out.stderr
    assert int(words[1]) >= 1
