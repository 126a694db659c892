#!/usr/bin/env bash
# tests/fuzz/campaign.sh: the long fuzz campaigns, by hand (never in CI). Runs each named target
# (default: all eleven) of the `fuzz` preset for SECONDS s (default 600) on one core, PARALLEL
# targets at a time (default 1), from a copy of its corpus and regressions, so that the repo's
# corpus is not touched. Prints one line per target: executions, exec/s, edge coverage (cov),
# features (ft), corpus size, peak RSS and findings (crash-, leak-, timeout-, oom- files).
#   usage: bash tests/fuzz/campaign.sh [-t SECONDS] [-p PARALLEL] [-o WORKDIR] [TARGET ...]
# Needs `cmake --preset fuzz && cmake --build --preset fuzz` first. Work folder (default
# /tmp/wallpush-campaign): TARGET/corpus (the grown corpus), TARGET/log (libFuzzer's output),
# TARGET/ findings. Exit 1 when any target had a finding.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
seconds=600 parallel=1 work=/tmp/wallpush-campaign
while getopts "t:p:o:" opt; do
  case $opt in
    t) seconds=$OPTARG ;; p) parallel=$OPTARG ;; o) work=$OPTARG ;;
    *) echo "usage: $0 [-t SECONDS] [-p PARALLEL] [-o WORKDIR] [TARGET ...]" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scenario vehicle sweep sensor_model params mapping canonical_log ati motive ulog2csv ulog)
for t in "${targets[@]}"; do
  [ -x "$root/build-fuzz/tests/fuzz/fuzz_$t" ] || {
    echo "campaign.sh: $root/build-fuzz/tests/fuzz/fuzz_$t missing: build the fuzz preset first" >&2; exit 2; }
done

# One campaign: fresh work folder, corpus = repo corpus + regressions, libFuzzer for $seconds.
campaign() {
  local t=$1 d="$work/$1"
  rm -rf "$d" && mkdir -p "$d/corpus"
  cp "$root/tests/fuzz/corpus/$t"/* "$d/corpus/"
  [ -d "$root/tests/fuzz/regressions/$t" ] && cp "$root/tests/fuzz/regressions/$t"/* "$d/corpus/"
  (cd "$d" && "$root/build-fuzz/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 \
     -rss_limit_mb=2048 -dict="$root/tests/fuzz/dict/$t.dict" -print_final_stats=1 \
     -artifact_prefix="$d/" corpus > log 2>&1) || true
}

running=0
for t in "${targets[@]}"; do
  campaign "$t" &
  running=$((running + 1))
  if [ "$running" -ge "$parallel" ]; then wait -n || true; running=$((running - 1)); fi
done
wait

found=0
printf '%-14s %12s %8s %6s %7s %7s %8s %s\n' target executions exec/s cov ft corpus rss_MB findings
for t in "${targets[@]}"; do
  d="$work/$t" log="$work/$t/log"
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
  rss=$(sed -n 's/^stat::peak_rss_mb: *//p' "$log")
  last=$(grep -E '^#[0-9]+.*cov: ' "$log" | tail -1)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<< "$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<< "$last")
  corp=$(ls "$d/corpus" | wc -l)
  finds=$(cd "$d" && ls -d crash-* leak-* timeout-* oom-* slow-unit-* 2>/dev/null | tr '\n' ' ' || true)
  [ -z "$finds" ] || found=1
  printf '%-14s %12s %8s %6s %7s %7s %8s %s\n' "$t" "${execs:-?}" "${rate:-?}" "${cov:-?}" "${ft:-?}" "$corp" \
    "${rss:-?}" "${finds:-none}"
done
exit $found
