#!/usr/bin/env python3
"""bench/results_table.py: renders the results file of bench/run.sh as the Markdown that
bench/README.md quotes (its context line, the Google Benchmark table, the ratios the README
discusses and the Python timings). Python 3 standard library only.

    bench/results_table.py [RESULTS]                   print the Markdown
    bench/results_table.py [RESULTS] --update README   replace README's generated block
    bench/results_table.py [RESULTS] --check README    exit 1 if README's block is not RESULTS'

RESULTS defaults to bench/results.json. The generated block of README lies between the lines
BEGIN and END below; everything between them is replaced, nothing outside them is touched.
"""

import argparse
import json
import pathlib
import sys

HERE = pathlib.Path(__file__).resolve().parent
BEGIN = "<!-- BEGIN bench/results_table.py: generated from the results file, do not edit -->"
END = "<!-- END bench/results_table.py -->"

PREFIXES = [(1e9, "G"), (1e6, "M"), (1e3, "k"), (1.0, ""), (1e-3, "m"), (1e-6, "µ"), (1e-9, "n")]


def si(x, unit, digits=3):
    """x in `unit` with an SI prefix and `digits` significant digits: 0.000334 s -> '334 µs'."""
    if x is None:
        return ""
    if x == 0:
        return f"0 {unit}"
    for scale, prefix in PREFIXES:
        if abs(x) >= scale * 0.9995:
            break
    v = x / scale
    decimals = max(0, digits - 1 - (len(str(int(abs(v)))) - 1))
    # A prefix joins a unit symbol (ms, MB); before a word it stands alone (M steps/s).
    return f"{v:.{decimals}f} {prefix}{unit}" if unit in ("s", "B") or not prefix else f"{v:.{decimals}f} {prefix} {unit}"


def ms(x):
    """Seconds as python_run.py prints them (ms, one or two decimals)."""
    return f"{1e3 * x:.2f} ms" if 1e3 * x < 10 else f"{1e3 * x:.1f} ms"


def us(x):
    """Seconds as python_run.py prints them per update or call (µs, two decimals)."""
    return f"{1e6 * x:.2f} µs"


def ratio(x):
    return f"{x:.2f}"


# Counters the programs report, as (label, how to show the value). items_per_second is plant
# steps per second in every program of bench/ (each one counts steps with SetItemsProcessed).
RATES = {
    "items_per_second": "steps/s",
    "run_steps_per_second": "run-steps/s",
    "runs_per_second": "runs/s",
}
COUNTERS = {
    "rows": ("rows", lambda v: f"{v:,.0f}"),
    "max_rss_MB": ("max RSS", lambda v: si(v * 1024 * 1024, "B")),  # ru_maxrss / 1024: MiB
    "sliding_share": ("sliding", lambda v: f"{100 * v:.0f} % of steps"),
}


def counters(b):
    rates, other = [], []
    for k, v in b["counters"].items():
        if k in RATES:
            rates.append(si(v, RATES[k]))
        elif k in COUNTERS:
            label, show = COUNTERS[k]
            other.append(f"{label} {show(v)}")
        else:
            other.append(f"{k} {v:.3g}")
    return "; ".join(rates), "; ".join(other)


def context_line(r):
    c = r["context"]
    mode = f"{c['mode']} mode, {c['repetitions']} repetitions"
    mode += f", minimum time {c['min_time_s']:g} s" if c.get("min_time_s") else ", the library's minimum time"
    if c.get("filter"):
        mode += f", filter `{c['filter']}`"
    g = c.get("git")
    commit = f"commit `{g['commit'][:7]}`{' with local changes' if g['dirty'] else ''}" if g else "no git commit"
    s = c.get("scripts_git")
    if s and g and (s["commit"] != g["commit"] or s["dirty"]):
        commit += f" (bench scripts: `{s['commit'][:7]}`{' with local changes' if s['dirty'] else ''})"
    cpu = c.get("cpu_model") or "unknown CPU"
    if c.get("cpu_mhz"):
        cpu += f" at {c['cpu_mhz'] / 1000:.2f} GHz"
    lb, la = c["load_average_before"], c["load_average_after"]
    load = (f"load average (1, 5, 15 min) {lb[0]:.2f}, {lb[1]:.2f}, {lb[2]:.2f} before and "
            f"{la[0]:.2f}, {la[1]:.2f}, {la[2]:.2f} after")
    comp = c.get("compiler") or {}
    build = c.get("build_type") or "unknown build type"
    if comp.get("id"):
        build += f", {comp['id']} {comp['version']}"
    if c.get("cxx_flags"):
        build += f" `{c['cxx_flags']}`"
    return (f"`bench/run.sh` ({mode}) on {c['date_utc']}, {commit}; {cpu}, {c['cores']} cores, {load}; "
            f"{build}; {c['duration_s']:.0f} s in all.")


def benchmark_table(r):
    rows = ["| program | benchmark | real time | CPU time | real time, min to max | rates | per | other counters | repetitions |",
            "|---|---|---:|---:|---:|---:|---|---|---:|"]
    for b in r["benchmarks"]:
        rates, other = counters(b)
        cpu = si(b["cpu_time_s"], "s") + (" (process)" if b.get("cpu_time_is_process") else "")
        spread = f"{si(b['real_time_min_s'], 's')} to {si(b['real_time_max_s'], 's')}"
        per = b["rates_per"] if rates else ""
        rows.append(f"| `{b['program']}` | `{b['name']}` | {si(b['real_time_s'], 's')} | {cpu} | {spread} | {rates} | "
                    f"{per} | {other} | {b['repetitions']} ({b['aggregate']}) |")
    return rows


# The ratios bench/README.md discusses: (label, numerator, denominator, counter).
RATIOS = [
    ("spring plant with controller / bare Box2D world", "BM_SpringPlantWithController", "BM_BareBox2dWorld", "items_per_second"),
    ("spring3d stuck / sim2d stuck", "BM_Spring3dStuck", "BM_Sim2dStuck", "items_per_second"),
    ("lock-step sweep, 2 jobs / 1 job", "BM_SweepLockstep/2", "BM_SweepLockstep/1", "run_steps_per_second"),
    ("scalar sweep, 2 jobs / 1 job", "BM_SweepScalar/2", "BM_SweepScalar/1", "run_steps_per_second"),
    ("lock-step / scalar sweep, 1 job", "BM_SweepLockstep/1", "BM_SweepScalar/1", "run_steps_per_second"),
    ("rigid plant / multibody plant, Euler, no noise", "BM_RigidEulerNoNoise", "BM_MultibodyEulerNoNoise", "items_per_second"),
    ("reading / reading and fitting (real time)", "BM_Read600kRows", "BM_Fit600kRows", None),
]


def ratio_table(r):
    by = {b["name"]: b for b in r["benchmarks"]}
    rows = []
    for label, a, b, counter in RATIOS:
        if a in by and b in by:
            if counter:
                x, y = by[a]["counters"].get(counter), by[b]["counters"].get(counter)
            else:
                x, y = by[a]["real_time_s"], by[b]["real_time_s"]
            if x and y:
                what = RATES.get(counter, "real time") if counter else "real time"
                rows.append(f"| {label} | {ratio(x / y)} | medians' {what} |")
    if not rows:
        return []
    return ["| ratio | value | of |", "|---|---:|---|"] + rows


def python_tables(r):
    p = r.get("python_run") or {}
    if "skipped" in p:
        return [f"Python timings: not run ({p['skipped']})."]
    out = []
    if p.get("run_vs_program"):
        first = p["run_vs_program"][0]
        out += [f"`bench/python_run.py`, `wallpush.run` against `wallpush run`: report-step-response over "
                f"{first['duration_s']:g} s simulated, {first['of']}:", "",
                "| rows | program's process | `wallpush.run` | loop, program | loop, `wallpush.run` |",
                "|---|---:|---:|---:|---:|"]
        for c in p["run_vs_program"]:
            rows = f"at {c['output_rate_Hz']:g} Hz" if c["output_rate_Hz"] else "none"
            out.append(f"| {rows} | {ms(c['program_process_s'])} | {ms(c['wallpush_run_s'])} | "
                       f"{si(c['loop_steps_per_s_program'], 'steps/s')} | {si(c['loop_steps_per_s_wallpush_run'], 'steps/s')} |")
        out.append("")
    if p.get("controllers"):
        first = p["controllers"][0]
        out += [f"Controllers: report-step-response over {first['duration_s']:g} s ({first['updates']} updates at "
                f"{first['controller_rate_Hz']:g} Hz), {first['repeats']} repeats, best / median:", "",
                "| controller | rows | run | ratio to (a) | extra per update |", "|---|---|---:|---:|---:|"]
        for blk in p["controllers"]:
            rows = f"at {blk['output_rate_Hz']:g} Hz" if blk["output_rate_Hz"] else "none"
            for c in blk["cases"]:
                if "ratio_to_a_best" in c:
                    rat = f"{ratio(c['ratio_to_a_best'])} / {ratio(c['ratio_to_a_median'])}"
                    extra = f"{us(c['extra_per_update_s_best'])} / {us(c['extra_per_update_s_median'])}"
                else:
                    rat, extra = "1", ""
                out.append(f"| ({c['case']}) {c['name']} | {rows} | {ms(c['best_s'])} / {ms(c['median_s'])} | "
                           f"{rat} | {extra} |")
        out.append("")
    if p.get("update_alone"):
        parts = [f"({c['case']}) {c['name']} {us(c['best_s'])} / {us(c['median_s'])}" for c in p["update_alone"]]
        out += ["The `update` alone, called from Python with one Measurement and one Setpoints (best / median): "
                + "; ".join(parts) + "."]
    while out and out[-1] == "":
        out.pop()
    return out


def render(r):
    lines = [context_line(r), ""]
    lines += benchmark_table(r)
    ratios = ratio_table(r)
    if ratios:
        lines += ["", "Ratios of the medians above:", ""] + ratios
    py = python_tables(r)
    if py:
        lines += [""] + py
    return "\n".join(lines) + "\n"


def block(text):
    return f"{BEGIN}\n{text}{END}\n"


def replaced(readme_text, text):
    """README's text with its generated block replaced (the block must be there once)."""
    if readme_text.count(BEGIN) != 1 or readme_text.count(END) != 1:
        raise SystemExit(f"results_table.py: the README needs the lines {BEGIN!r} and {END!r} once each")
    head, rest = readme_text.split(BEGIN + "\n", 1)
    _, tail = rest.split(END + "\n", 1)
    return head + block(text) + tail


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("results", nargs="?", default=str(HERE / "results.json"))
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--update", metavar="README", help="replace README's generated block")
    g.add_argument("--check", metavar="README", help="exit 1 if README's block differs from RESULTS'")
    a = ap.parse_args()
    try:
        r = json.loads(pathlib.Path(a.results).read_text())
    except (OSError, ValueError) as e:
        raise SystemExit(f"results_table.py: cannot read {a.results}: {e}")
    text = render(r)
    if a.update or a.check:
        path = pathlib.Path(a.update or a.check)
        old = path.read_text()
        new = replaced(old, text)
        if a.check:
            if new != old:
                print(f"results_table.py: {path}'s table is not {a.results}'s (run with --update)", file=sys.stderr)
                return 1
            return 0
        if new != old:
            path.write_text(new)
        return 0
    sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
