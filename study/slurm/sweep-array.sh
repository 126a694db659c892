#!/usr/bin/env bash
# study/slurm/sweep-array.sh: one Slurm job-array task of a wallpush sweep, or its merge.
#
#   submit (both jobs at once):  study/slurm/sweep-array.sh submit SWEEP.yaml OUTDIR N [sbatch options...]
#     -> sbatch --array=0-(N-1) this script (task I runs shard I/N into OUTDIR/part-I, with
#        --resume, so a requeued task keeps its finished blocks), then a merge job with
#        --dependency=afterok:<array job> that writes OUTDIR/merged. Prints both job ids.
#   task (what each array task runs):  sweep-array.sh shard SWEEP.yaml OUTDIR
#   merge job:                          sweep-array.sh merge SWEEP.yaml OUTDIR
# WALLPUSH names the program (default: wallpush on PATH); each task uses its
# SLURM_CPUS_PER_TASK cores (give sbatch -c/--cpus-per-task; default 1).
#SBATCH --job-name=wallpush-sweep
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail
WALLPUSH="${WALLPUSH:-wallpush}"
mode="${1:?usage: sweep-array.sh submit|shard|merge SWEEP.yaml OUTDIR [N [sbatch options]]}"
sweep="${2:?missing SWEEP.yaml}"
out="${3:?missing OUTDIR}"
case "$mode" in
  submit)
    n="${4:?missing N (number of shards)}"
    shift 4
    self="$(readlink -f "$0")"
    mkdir -p "$out"
    array=$(sbatch --parsable --array=0-$((n - 1)) --output="$out/slurm-%A_%a.out" --export=ALL "$@" \
            "$self" shard "$(readlink -f "$sweep")" "$(readlink -f "$out")")
    array="${array%%;*}"
    merge=$(sbatch --parsable --dependency=afterok:"$array" --job-name=wallpush-merge --output="$out/slurm-merge-%j.out" \
            --export=ALL "$@" "$self" merge "$(readlink -f "$sweep")" "$(readlink -f "$out")")
    echo "array ${array} merge ${merge%%;*}"
    ;;
  shard)
    i="${SLURM_ARRAY_TASK_ID:?not inside a Slurm array task}"
    n="${SLURM_ARRAY_TASK_COUNT:?not inside a Slurm array task}"
    exec "$WALLPUSH" sweep "$sweep" -o "$out/part-$i" --shard "$i/$n" --resume --jobs "${SLURM_CPUS_PER_TASK:-1}" --no-plots
    ;;
  merge)
    parts=()
    for d in "$out"/part-*; do parts+=("$d"); done
    exec "$WALLPUSH" merge "${parts[@]}" -o "$out/merged"
    ;;
  *)
    echo "sweep-array.sh: unknown mode '$mode' (submit, shard or merge)" >&2
    exit 2
    ;;
esac
