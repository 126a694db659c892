#!/usr/bin/env bash
# bench/long_runs.sh: long-run memory and time measurements: one simulated
# hour at 1 kHz on the rigid, the spring and the spring3d plant, and sweeps of 10,000 runs, each also at a
# tenth of its length, so that growth with the run length or the number of runs shows.
#
#   bench/long_runs.sh WALLPUSH [WORKDIR]      (builds nothing; WALLPUSH = path of the program)
#
# For every case and both lengths it runs the program twice, one case at a time:
#   1. plainly under /usr/bin/time: elapsed wall time (s) and the largest resident set (kB) of
#      the process tree (wallpush, and gnuplot when it draws the plots);
#   2. under heaptrack: the peak heap of the wallpush process alone (bytes; heaptrack_print
#      prints it with 1000-based K/M/G and two decimals, converted here).
# Cases: LONG_RUNS_CASES="rigid-50Hz rigid-1kHz spring-100Hz spring-1kHz spring3d-100Hz
# spring3d-1kHz sweep-lockstep sweep-scalar sweep-spring sweep-hour" (default: all; spring3d: the
# contact-yaw step under 20 dBW, the tip stuck); JOBS=N sweep worker threads [2]. Outputs are
# deleted after each run (a 1 kHz hour is 1.2 to 1.6 GB of CSV); logs and heaptrack files stay
# in WORKDIR [a new temporary folder]. Not part of CI: the whole set takes about 6 minutes on a
# 2-core machine (figures and what they show: bench/README.md).
set -euo pipefail

WALLPUSH=${1:?usage: bench/long_runs.sh WALLPUSH [WORKDIR]}
WALLPUSH=$(realpath "$WALLPUSH")
[ -x "$WALLPUSH" ] || { echo "long_runs.sh: $WALLPUSH is not an executable" >&2; exit 2; }
WORK=${2:-$(mktemp -d -t wallpush-long-runs.XXXXXX)}
mkdir -p "$WORK"
WORK=$(realpath "$WORK")
SCENARIOS=$(cd "$(dirname "$0")/../scenarios" && pwd)
CASES=${LONG_RUNS_CASES:-rigid-50Hz rigid-1kHz spring-100Hz spring-1kHz spring3d-100Hz spring3d-1kHz sweep-lockstep sweep-scalar sweep-spring sweep-hour}
JOBS=${JOBS:-2}
for tool in heaptrack heaptrack_print /usr/bin/time; do
  command -v "$tool" > /dev/null || { echo "long_runs.sh: $tool is not installed" >&2; exit 2; }
done

# A Monte Carlo sweep file: POINTS force values x SEEDS repeats of DURATION s on PLANT.
write_sweep() {  # file plant duration points seeds
  cat > "$1" <<EOF
# written by bench/long_runs.sh: $(($4 * $5)) runs of $3 s on the $2 plant
name: long-runs-$2
scenario:
  duration: $3
  plant: $2
  saturation: true
  controller: {type: contact, rate: 50}
  disturbance: {power_dbw: 20}
  output: {rate: 0, plots: false}
seed: 11
seeds: $5
axes:
  - {key: setpoints.force, from: 10, to: 34, steps: $4}
EOF
}

# Sets ARGS, the program's arguments for CASE at LENGTH (tenth|full), into output folder OUT.
set_args() {  # case length out
  local c=$1 len=$2 out=$3 dur n
  if [ "$len" = full ]; then dur=3600 n=100; else dur=360 n=10; fi
  case $c in
    rigid-50Hz)   ARGS=(run "$SCENARIOS/report-force-ramp.yaml" --set duration=$dur) ;;
    rigid-1kHz)   ARGS=(run "$SCENARIOS/report-force-ramp.yaml" --set duration=$dur --set output.rate=1000) ;;
    spring-100Hz) ARGS=(run "$SCENARIOS/spring-force-ramp.yaml" --set duration=$dur) ;;
    spring-1kHz)  ARGS=(run "$SCENARIOS/spring-force-ramp.yaml" --set duration=$dur --set output.rate=1000) ;;
    spring3d-100Hz) ARGS=(run "$SCENARIOS/report-step-response.yaml" --set plant=spring3d --set duration=$dur
                          --set disturbance.power_dbw=20) ;;
    spring3d-1kHz)  ARGS=(run "$SCENARIOS/report-step-response.yaml" --set plant=spring3d --set duration=$dur
                          --set disturbance.power_dbw=20 --set output.rate=1000) ;;
    sweep-lockstep) write_sweep "$WORK/rigid-$len.yaml" rigid 1.0 "$n" 100
                    ARGS=(sweep "$WORK/rigid-$len.yaml" -j "$JOBS") ;;
    sweep-scalar)   write_sweep "$WORK/rigid-$len.yaml" rigid 1.0 "$n" 100
                    ARGS=(sweep "$WORK/rigid-$len.yaml" -j "$JOBS" --no-lockstep) ;;
    sweep-spring)   write_sweep "$WORK/spring-$len.yaml" spring2d 0.1 "$n" 100
                    ARGS=(sweep "$WORK/spring-$len.yaml" -j "$JOBS") ;;
    sweep-hour)     write_sweep "$WORK/hour-$len.yaml" rigid "$dur" 1 16  # 16 lock-step runs of an hour at 10 N
                    ARGS=(sweep "$WORK/hour-$len.yaml" -j "$JOBS") ;;
    *) echo "long_runs.sh: unknown case '$c'" >&2; exit 2 ;;
  esac
  ARGS+=(-o "$out" -q)
}

# heaptrack's "peak heap memory consumption: 236.07K" in bytes (1000-based units).
peak_bytes() {
  heaptrack_print -f "$1" 2>/dev/null | awk '/^peak heap memory consumption:/ {
    v = $5; u = substr(v, length(v)); n = substr(v, 1, length(v) - 1)
    m = (u == "K") ? 1e3 : (u == "M") ? 1e6 : (u == "G") ? 1e9 : 1
    if (u ~ /[0-9]/) { n = v; m = 1 }
    printf "%.0f", n * m }'
}

# What the run reports of itself: simulated steps (run) or runs (sweep).
work_done() {  # out
  if [ -f "$1/summary.json" ]; then
    grep -o '"steps": [0-9]*' "$1/summary.json" | head -1 | awk '{print $2 " steps"}'
  elif [ -f "$1/sweep.json" ]; then
    echo "$(grep -o '"runs": [0-9]*' "$1/sweep.json" | head -1 | awk '{print $2}') runs" \
         "$(grep -o '"run_steps": [0-9]*' "$1/sweep.json" | head -1 | awk '{print $2}') steps"
  fi
}

printf '# wallpush long runs, %s, %s\n' "$(date -u +%Y-%m-%dT%H:%MZ)" "$WALLPUSH"
printf '%-15s %-6s %-26s %8s %11s %13s\n' case length work wall_s max_rss_kB peak_heap_B
for c in $CASES; do
  for len in tenth full; do
    out="$WORK/out-$c-$len"
    set_args "$c" "$len" "$out"
    /usr/bin/time -f '%e %M' -o "$WORK/$c-$len.time" "$WALLPUSH" "${ARGS[@]}" > "$WORK/$c-$len.log" 2>&1 ||
      { echo "long_runs.sh: '$c' ($len) failed, see $WORK/$c-$len.log" >&2; exit 1; }
    done_what=$(work_done "$out")
    rm -rf "$out"
    rm -f "$WORK/$c-$len.zst"
    heaptrack -o "$WORK/$c-$len" "$WALLPUSH" "${ARGS[@]}" > "$WORK/$c-$len.heaptrack.log" 2>&1 ||
      { echo "long_runs.sh: '$c' ($len) failed under heaptrack, see $WORK/$c-$len.heaptrack.log" >&2; exit 1; }
    rm -rf "$out"
    read -r wall rss < "$WORK/$c-$len.time"
    peak=$(peak_bytes "$WORK/$c-$len.zst")
    printf '%-15s %-6s %-26s %8s %11s %13s\n' "$c" "$len" "${done_what// /_}" "$wall" "$rss" "$peak"
    [ "$len" = tenth ] && tenth_peak=$peak
  done
  awk -v a="$tenth_peak" -v b="$peak" -v c="$c" 'BEGIN { printf "%-15s peak full / tenth = %.3f\n", c, b / a }'
done
echo "# logs and heaptrack files: $WORK"
