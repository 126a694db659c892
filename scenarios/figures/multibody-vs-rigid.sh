#!/usr/bin/env bash
# scenarios/figures/multibody-vs-rigid.sh: makes multibody-vs-rigid.png:
# contact yaw (rad) and lateral force (N) of the 0.08 rad contact-yaw step at 0.4 s under the
# report's gains, rigid plant (the report's model) against the exact multibody plant, at 2, 6
# and 15 N (report-step-response.yaml, RK4, 4 s, rows at 1 kHz). Usage, from the top folder:
#   bash scenarios/figures/multibody-vs-rigid.sh [build/app/wallpush]
set -euo pipefail
exe=${1:-build/app/wallpush}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for force in 2 6 15; do
  for plant in rigid multibody; do
    "$exe" run --no-plots scenarios/report-step-response.yaml -q -o "$out/$plant-$force" \
      --set plant="$plant" --set integrator=rk4 --set duration=4 --set output.rate=1000 \
      --set "setpoints.force=$force" --set "setpoints.contact_yaw=[[0, 0], [0.4, 0], [0.4, 0.08]]"
  done
done
gnuplot -e "dir='$out'" scenarios/figures/multibody-vs-rigid.gp > scenarios/figures/multibody-vs-rigid.png
