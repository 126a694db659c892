#!/usr/bin/env bash
# tests/study/slurm_local.sh: start a one-node Slurm (munged, slurmctld, slurmd) on this host in
# a scratch folder, submit a sweep as a job array plus a dependent merge with the shipped
# script, wait for both, and stop every daemon it started (by their pid files).
# Usage: slurm_local.sh WORKDIR WALLPUSH_EXE SWEEP_ARRAY_SCRIPT SWEEP.yaml N
# Needs root, slurm-wlm and munge (the caller checks). Exit 0 when both jobs completed.
set -euo pipefail
work="$1" exe="$2" script="$3" sweep="$4" n="$5"
mkdir -p "$work"/{state,spool,log,run}
host="$(hostname -s)"
cpus="$(nproc)"
mem=$(( $(awk '/MemTotal/ {print int($2 / 1024)}' /proc/meminfo) * 9 / 10 ))
conf="$work/slurm.conf"
cat > "$conf" <<CONF
ClusterName=wallpushtest
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
ReturnToService=2
SlurmctldPort=16817
SlurmdPort=16818
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/run/slurmctld.pid
SlurmdPidFile=$work/run/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$conf"
started_munge=""
cleanup() {
  for f in "$work/run/slurmd.pid" "$work/run/slurmctld.pid"; do
    [ -f "$f" ] && kill "$(cat "$f")" 2>/dev/null || true
  done
  if [ -n "$started_munge" ] && [ -f /run/munge/munged.pid ]; then kill "$(cat /run/munge/munged.pid)" 2>/dev/null || true; fi
  sleep 1
}
trap cleanup EXIT
# munge: key, run folder, daemon as the munge user (unless one already answers).
if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
  [ -f /etc/munge/munge.key ] || mungekey -c
  chown munge:munge /etc/munge/munge.key && chmod 400 /etc/munge/munge.key
  mkdir -p /run/munge /var/log/munge /var/lib/munge && chown munge:munge /run/munge /var/log/munge /var/lib/munge
  runuser -u munge -- /usr/sbin/munged
  started_munge=1
  for _ in $(seq 50); do munge -n 2>/dev/null | unmunge >/dev/null 2>&1 && break; sleep 0.1; done
fi
slurmctld -f "$conf"
slurmd -f "$conf"
for _ in $(seq 60); do
  sinfo -h -o '%T' 2>/dev/null | grep -q idle && break
  sleep 0.5
done
sinfo -h -o '%T' | grep -q idle || { echo "slurm node did not come up"; cat "$work"/log/*.log; exit 1; }
ids=$(WALLPUSH="$exe" bash "$script" submit "$sweep" "$work/out" "$n" --cpus-per-task=1 --chdir="$work")
echo "$ids"
merge=$(echo "$ids" | awk '{print $4}')
array=$(echo "$ids" | awk '{print $2}')
for _ in $(seq 600); do
  [ -z "$(squeue -h -j "$array,$merge" 2>/dev/null)" ] && break
  sleep 0.5
done
state=$(scontrol show job "$merge" 2>/dev/null | grep -o 'JobState=[A-Z]*' || true)
echo "merge job: $state"
[ -f "$work/out/merged/runs.csv" ] || { cat "$work"/out/slurm-*.out 2>/dev/null; exit 1; }
