"""bench/python_run.py: the cost of wallpush.run (Python) against `wallpush run` (the program) for
the same scenario (issue 14: within 10 %). Not part of CI; prints one line a case.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_run.py build/src/app/wallpush [REPEATS]

For each case (report-step-response for 100 s of simulated time, 100 000 plant steps at 1 kHz,
with rows at 100 Hz and without rows) it takes the best of REPEATS (5) of: the program's whole
process (start, parse, run, CSV and summary.json, exit), wallpush.run's call (parse, run, the
columns as NumPy arrays), and the loop's own steps_per_second of each summary (1/s).
"""

import json
import pathlib
import subprocess
import sys
import tempfile
import time

import wallpush

SCENARIO = pathlib.Path(__file__).resolve().parents[1] / "scenarios" / "report-step-response.yaml"


def main(exe, repeats=5):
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


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 5)
