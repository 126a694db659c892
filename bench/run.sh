#!/usr/bin/env bash
# bench/run.sh: runs every benchmark of a build and writes ONE results file (JSON) with the
# context of the measurement; bench/results_table.py renders it as the table of bench/README.md.
#
#   bench/run.sh [--quick] [--filter REGEX] [--repetitions N] [--min-time S] [--no-python]
#                [BUILD_DIR] [OUT]
#
# BUILD_DIR [build, under the repository]: a configured and built CMake build tree; the programs
# are BUILD_DIR/bench/bench_{rigid,spring,spring3d,sweep,fit}. OUT [bench/results.json].
#
#   --quick          3 repetitions, 0.05 s minimum time per benchmark: checks the script (a few
#                    seconds per program; bench_fit and bench_sweep fix their own iterations)
#   --filter REGEX   passed to every program as --benchmark_filter (a leading '-' excludes);
#                    the Python timings are the benchmark named python_run
#   --repetitions N  repetitions of every benchmark [full 5, quick 3]; the median is reported
#   --min-time S     Google Benchmark's minimum time per repetition, s [the library's default]
#   --no-python      leave out the Python timings (bench/python_run.py)
#
# Besides the Google Benchmark programs it runs bench/python_run.py (a few seconds) when the
# build has the Python package (WALLPUSH_PYTHON): the Python interpreter CMake found, with
# PYTHONPATH=BUILD_DIR/python, against BUILD_DIR's wallpush program. bench/long_runs.sh is not
# run: it takes minutes and needs heaptrack (see bench/README.md).
#
# Exit status: 0 on success; 2 for a usage error or a missing program (one line on stderr); 1 if
# a program fails (its output is kept, the line says where). OUT is replaced only on success.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
me=bench/run.sh
die() { echo "$me: $*" >&2; exit 2; }

mode=full filter="" repetitions="" min_time="" python=1 positional=()
while (($#)); do
  case $1 in
    --quick) mode=quick ;;
    --filter) (($# > 1)) || die "--filter needs a regular expression"; filter=$2; shift ;;
    --filter=*) filter=${1#*=} ;;
    --repetitions) (($# > 1)) || die "--repetitions needs a number"; repetitions=$2; shift ;;
    --repetitions=*) repetitions=${1#*=} ;;
    --min-time) (($# > 1)) || die "--min-time needs seconds"; min_time=$2; shift ;;
    --min-time=*) min_time=${1#*=} ;;
    --no-python) python=0 ;;
    -h | --help) sed -n '2,/^set -euo/{/^set -euo/d;s/^# \{0,1\}//;p}' "${BASH_SOURCE[0]}"; exit 0 ;;
    --) shift; positional+=("$@"); break ;;
    -*) die "unknown option '$1' (see --help)" ;;
    *) positional+=("$1") ;;
  esac
  shift
done
((${#positional[@]} <= 2)) || die "at most two arguments, BUILD_DIR and OUT (see --help)"
build=${positional[0]:-$root/build}
out=${positional[1]:-$here/results.json}
if [ "$mode" = quick ]; then
  repetitions=${repetitions:-3} min_time=${min_time:-0.05}
else
  repetitions=${repetitions:-5}
fi
[[ $repetitions =~ ^[1-9][0-9]*$ ]] || die "--repetitions must be a positive integer, not '$repetitions'"
[[ -z $min_time || $min_time =~ ^[0-9]+([.][0-9]+)?$ ]] || die "--min-time must be seconds, not '$min_time'"
[ -d "$build" ] || die "no build directory $build"
build=$(cd "$build" && pwd)
out_dir=$(dirname "$out")
[ -d "$out_dir" ] || die "no directory $out_dir for $out"
out="$(cd "$out_dir" && pwd)/$(basename "$out")"
command -v python3 > /dev/null || die "python3 is needed to write the results file"

programs=(bench_rigid bench_spring bench_spring3d bench_sweep bench_fit)
for p in "${programs[@]}"; do
  [ -x "$build/bench/$p" ] || die "missing benchmark program $build/bench/$p (build the target $p)"
done

# Does NAME pass the filter (Google Benchmark's rule: a regex, a leading '-' negates)?
passes_filter() {
  [ -z "$filter" ] && return 0
  if [ "${filter:0:1}" = - ]; then [[ ! $1 =~ ${filter:1} ]]; else [[ $1 =~ $filter ]]; fi
}

# The Python timings: the interpreter and package of the build, and its wallpush program.
cache_value() {  # a variable of the build's CMake cache, or nothing
  [ -f "$build/CMakeCache.txt" ] || return 0
  sed -n "s/^$1:[A-Z]*=//p" "$build/CMakeCache.txt" | head -1
}
py_exe="" wallpush="" python_skipped=""
if ((python == 0)); then
  python_skipped="--no-python"
elif ! passes_filter python_run; then
  python_skipped="filtered out"
elif [[ ! $(cache_value WALLPUSH_PYTHON) =~ ^(ON|TRUE|YES|1)$ ]]; then
  python_skipped="the build has no Python package (WALLPUSH_PYTHON is not ON)"
else
  py_exe=$(cache_value Python_EXECUTABLE)
  if [ -z "$py_exe" ] || [ ! -x "$py_exe" ]; then die "missing Python interpreter '$py_exe' of the build (or pass --no-python)"; fi
  compgen -G "$build/python/wallpush/_wallpush*.so" > /dev/null ||
    die "missing Python package $build/python/wallpush (build the Python target, or pass --no-python)"
  for w in "$build/app/wallpush" "$build/src/app/wallpush"; do [ -x "$w" ] && { wallpush=$w; break; }; done
  [ -n "$wallpush" ] || die "missing program $build/app/wallpush (build the target wallpush, or pass --no-python)"
fi

# Git state of a tree: "COMMIT DIRTY" (dirty: tracked files differ from HEAD), or nothing.
git_state() {
  local c
  c=$(git -C "$1" rev-parse HEAD 2> /dev/null) || return 0
  if [ -n "$(git -C "$1" status --porcelain --untracked-files=no 2> /dev/null)" ]; then echo "$c true"; else echo "$c false"; fi
}
source_dir=$(cache_value CMAKE_HOME_DIRECTORY)
[ -n "$source_dir" ] && [ -d "$source_dir" ] || source_dir=$root
read -r src_commit src_dirty <<< "$(git_state "$source_dir")" || true
read -r here_commit here_dirty <<< "$(git_state "$root")" || true

tmp=$(mktemp -d -t wallpush-bench-run.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() {  # keeps the programs' output for a look
  trap - EXIT
  echo "$me: $*" >&2
  exit 1
}

load_before=$(cut -d' ' -f1-3 /proc/loadavg)
started=$(date -u +%Y-%m-%dT%H:%M:%SZ)
t0=$(date +%s.%N)

ran=()
for p in "${programs[@]}"; do
  bin=$build/bench/$p
  list=("$bin" --benchmark_list_tests)
  [ -n "$filter" ] && list+=("--benchmark_filter=$filter")
  names=$("${list[@]}" 2> /dev/null) || fail "$bin --benchmark_list_tests failed"
  if [ -z "$names" ]; then
    echo "== $p: no benchmark matches the filter" >&2
    continue
  fi
  args=("$bin" "--benchmark_out=$tmp/$p.json" --benchmark_out_format=json
        "--benchmark_repetitions=$repetitions" --benchmark_display_aggregates_only=true)
  [ -n "$min_time" ] && args+=("--benchmark_min_time=$min_time")
  [ -n "$filter" ] && args+=("--benchmark_filter=$filter")
  echo "== $p" >&2
  (cd "$tmp" && "${args[@]}") > "$tmp/$p.log" 2>&1 || fail "$p failed (exit $?), its output: $tmp/$p.log"
  grep -E '^BM_' "$tmp/$p.log" | grep -v -E '_(mean|stddev|cv) ' >&2 || true  # the medians
  ran+=("$p")
done

python_repeats=""
if [ -n "$wallpush" ]; then
  if [ "$mode" = quick ]; then python_repeats=1; else python_repeats=9; fi
  echo "== python_run ($python_repeats repeats)" >&2
  (cd "$tmp" && PYTHONPATH="$build/python" PYTHONDONTWRITEBYTECODE=1 "$py_exe" "$here/python_run.py" \
     "$wallpush" "$python_repeats") > "$tmp/python_run.log" 2>&1 ||
    fail "bench/python_run.py failed (exit $?), its output: $tmp/python_run.log"
  cat "$tmp/python_run.log" >&2
fi
((${#ran[@]} > 0)) || [ -n "$wallpush" ] || die "no benchmark matches the filter '$filter'"

t1=$(date +%s.%N)
finished=$(date -u +%Y-%m-%dT%H:%M:%SZ)
load_after=$(cut -d' ' -f1-3 /proc/loadavg)
cpu_model=$(sed -n 's/^model name[[:space:]]*:[[:space:]]*//p' /proc/cpuinfo | head -1)
cores=$(nproc)

# Everything above goes to the assembler as NAME=VALUE arguments (no shell in between).
meta=(
  "mode=$mode" "repetitions=$repetitions" "min_time_s=$min_time" "filter=$filter"
  "started=$started" "finished=$finished" "duration_s=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }')"
  "load_before=$load_before" "load_after=$load_after" "cpu_model=$cpu_model" "cores=$cores"
  "build=$build" "source_dir=$source_dir" "src_commit=${src_commit:-}" "src_dirty=${src_dirty:-}"
  "scripts_dir=$root" "scripts_commit=${here_commit:-}" "scripts_dirty=${here_dirty:-}"
  "programs=${ran[*]:-}" "tmp=$tmp" "out=$tmp/results.json"
  "python_exe=$py_exe" "python_program=$wallpush" "python_repeats=$python_repeats" "python_skipped=$python_skipped"
)
python3 - "${meta[@]}" << 'PY' || fail "could not write the results file (outputs kept in $tmp)"
"""Assembles bench/run.sh's results file from the programs' JSON and python_run.py's lines."""
import glob, json, os, pathlib, re, sys

m = dict(a.split("=", 1) for a in sys.argv[1:])
tmp = pathlib.Path(m["tmp"])


def cmake_cache(build):
    vals = {}
    try:
        for line in pathlib.Path(build, "CMakeCache.txt").read_text(errors="replace").splitlines():
            mo = re.match(r"^([A-Za-z_][A-Za-z0-9_]*):[A-Z]+=(.*)$", line)
            if mo:
                vals[mo.group(1)] = mo.group(2)
    except OSError:
        pass
    return vals


def compiler(build, cache):
    """'GNU 12.2.0' from CMake's compiler record, else the compiler's path."""
    for f in sorted(glob.glob(os.path.join(build, "CMakeFiles", "*", "CMakeCXXCompiler.cmake")), reverse=True):
        text = pathlib.Path(f).read_text(errors="replace")
        cid = re.search(r'set\(CMAKE_CXX_COMPILER_ID "([^"]*)"\)', text)
        ver = re.search(r'set\(CMAKE_CXX_COMPILER_VERSION "([^"]*)"\)', text)
        if cid and ver:
            return {"id": cid.group(1), "version": ver.group(1), "path": cache.get("CMAKE_CXX_COMPILER")}
    return {"id": None, "version": None, "path": cache.get("CMAKE_CXX_COMPILER")}


def git(prefix, tree):
    if not m[prefix + "_commit"]:
        return None
    return {"tree": tree, "commit": m[prefix + "_commit"], "dirty": m[prefix + "_dirty"] == "true"}


def benchmarks(program):
    """One record per benchmark: the median aggregate (or the single run), its spread."""
    data = json.loads((tmp / f"{program}.json").read_text())
    runs, medians, order = {}, {}, []
    for b in data["benchmarks"]:
        name = b["run_name"]
        if name not in runs:
            runs[name] = []
            order.append(name)
        if b.get("run_type") == "aggregate":
            if b.get("aggregate_name") == "median":
                medians[name] = b
        else:
            runs[name].append(b)
    skip = {"name", "family_index", "per_family_instance_index", "run_name", "run_type", "repetitions",
            "repetition_index", "threads", "iterations", "real_time", "cpu_time", "time_unit",
            "aggregate_name", "aggregate_unit", "error_occurred", "error_message", "label"}
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
    out = []
    for name in order:
        reps = runs[name]
        if any(r.get("error_occurred") for r in reps):
            raise SystemExit(f"{program}: {name} reported an error: {reps[0].get('error_message')}")
        head = medians.get(name) or reps[0]
        unit = head["time_unit"]
        parts = name.split("/")
        basis = "real" if "real_time" in parts else "cpu"
        out.append({
            "program": program,
            "name": "/".join(p for p in parts if p not in ("real_time", "process_time") and not p.startswith("iterations:")),
            "run_name": name,
            "aggregate": "median" if name in medians else "single",
            "repetitions": len(reps),
            "iterations": [r["iterations"] for r in reps],
            "time_unit": unit,
            "real_time": head["real_time"],
            "cpu_time": head["cpu_time"],
            "real_time_s": head["real_time"] * scale[unit],
            "cpu_time_s": head["cpu_time"] * scale[unit],
            "real_time_min_s": min(r["real_time"] for r in reps) * scale[unit],
            "real_time_max_s": max(r["real_time"] for r in reps) * scale[unit],
            "cpu_time_is_process": "process_time" in parts,
            "rates_per": "wall second" if basis == "real" else "CPU second",
            "counters": {k: v for k, v in head.items() if k not in skip and isinstance(v, (int, float))},
        })
    return out, data.get("context", {})


def python_run(lines, repeats):
    """python_run.py's printed lines as figures (its units: ms and us; here s)."""
    ms, us = 1e-3, 1e-6

    def val(text, scale=1.0):  # the printed digits in s, without the binary noise of the scaling
        return float(f"{float(text) * scale:.6g}")

    res = {"program": m["python_program"], "python": m["python_exe"], "repeats": repeats,
           "run_vs_program": [], "controllers": [], "update_alone": [], "output": lines}
    num = r"(-?[0-9.]+(?:e[+-]?[0-9]+)?)"
    block = None
    for line in lines:
        if not line.strip():
            continue
        if mo := re.fullmatch(rf"(\d+) s at output\.rate (\d+) Hz: program {num} ms, wallpush\.run {num} ms; "
                              rf"loop {num} and {num} steps/s", line):
            d, rate, prog, run, lp, lr = mo.groups()
            res["run_vs_program"].append({
                "duration_s": val(d), "output_rate_Hz": val(rate), "of": f"best of {repeats}",
                "program_process_s": val(prog, ms), "wallpush_run_s": val(run, ms),
                "loop_steps_per_s_program": val(lp), "loop_steps_per_s_wallpush_run": val(lr)})
        elif mo := re.fullmatch(r"(\d+) s, .*?(\d+) updates at (\d+) Hz, output\.rate (\d+) Hz "
                                r"\(best / median of (\d+)\):", line):
            d, upd, hz, rate, n = mo.groups()
            block = {"duration_s": val(d), "updates": int(upd), "controller_rate_Hz": val(hz),
                     "output_rate_Hz": val(rate), "repeats": int(n), "cases": []}
            res["controllers"].append(block)
        elif mo := re.fullmatch(rf"\s+\(([a-d]) ([^)]*)\) its update called from Python: {num} / {num} us a call "
                                r"\(best / median\)", line):
            c, name, best, med = mo.groups()
            res["update_alone"].append({"case": c, "name": name, "best_s": val(best, us), "median_s": val(med, us)})
        elif mo := re.fullmatch(rf"\s+\(([a-d]) ([^)]*)\)\s+{num} /\s+{num} ms(?:\s+ratio to \(a\) {num} / {num}, "
                                rf"{num} / {num} us per update)?", line):
            if block is None:
                raise SystemExit(f"python_run.py: a case before its heading: {line!r}")
            c, name, best, med, rb, rm, pb, pm = mo.groups()
            case = {"case": c, "name": name, "best_s": val(best, ms), "median_s": val(med, ms)}
            if rb is not None:
                case.update({"ratio_to_a_best": val(rb), "ratio_to_a_median": val(rm),
                             "extra_per_update_s_best": val(pb, us), "extra_per_update_s_median": val(pm, us)})
            block["cases"].append(case)
        else:
            raise SystemExit(f"python_run.py printed a line this script does not know: {line!r}")
    return res


cache = cmake_cache(m["build"])
context = {
    "mode": m["mode"],
    "repetitions": int(m["repetitions"]),
    "min_time_s": float(m["min_time_s"]) if m["min_time_s"] else None,
    "filter": m["filter"] or None,
    "date_utc": m["started"],
    "finished_utc": m["finished"],
    "duration_s": float(m["duration_s"]),
    "git": git("src", m["source_dir"]),
    "scripts_git": git("scripts", m["scripts_dir"]) if m["scripts_dir"] != m["source_dir"] else None,
    "cpu_model": m["cpu_model"] or None,
    "cores": int(m["cores"]),
    "load_average_before": [float(x) for x in m["load_before"].split()],
    "load_average_after": [float(x) for x in m["load_after"].split()],
    "build_dir": m["build"],
    "build_type": cache.get("CMAKE_BUILD_TYPE") or None,
    "compiler": compiler(m["build"], cache),
}
bt = (cache.get("CMAKE_BUILD_TYPE") or "").upper()
context["cxx_flags"] = " ".join(f for f in (cache.get("CMAKE_CXX_FLAGS", ""), cache.get(f"CMAKE_CXX_FLAGS_{bt}", "") if bt else "") if f) or None
results = {"format": "wallpush-bench-results 1", "context": context, "benchmarks": []}
for p in m["programs"].split():
    recs, ctx = benchmarks(p)
    results["benchmarks"] += recs
    context.setdefault("cpu_mhz", ctx.get("mhz_per_cpu"))
    context.setdefault("benchmark_library_build_type", ctx.get("library_build_type"))
if m["python_program"]:
    lines = (tmp / "python_run.log").read_text().splitlines()
    results["python_run"] = python_run(lines, int(m["python_repeats"]))
else:
    results["python_run"] = {"skipped": m["python_skipped"]}
pathlib.Path(m["out"]).write_text(json.dumps(results, indent=1) + "\n")
PY
mv "$tmp/results.json" "$out"
done_names=("${ran[@]}")
[ -n "$wallpush" ] && done_names+=(python_run)
echo "$me: wrote $out ($mode mode, ${done_names[*]}, $(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.0f", b - a }') s)" >&2
