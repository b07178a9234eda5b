#!/usr/bin/env bash
# slurm-cluster.sh start|stop|status [DIR]: a one-node Slurm cluster on this machine, for
# the tests of the cluster path (README, "Running on a cluster"). start installs Debian's
# slurm-wlm and munge when they are missing, writes DIR/slurm.conf (this host as the one
# node with its real CPU count and memory), starts munged, slurmctld and slurmd, and waits
# until sinfo shows the node idle; DIR/env then holds the SLURM_CONF a client needs
# (`. DIR/env; srun -n1 hostname`). stop ends exactly the processes start started, by the
# process ids it wrote to DIR/pids. Needs root. DIR: default /tmp/gr-slurm.
# Ports: SLURMCTLD_PORT (default 6817) and SLURMD_PORT (6818).
set -euo pipefail
action=${1:-}
dir=${2:-/tmp/gr-slurm}
ctld_port=${SLURMCTLD_PORT:-6817}
slurmd_port=${SLURMD_PORT:-6818}
fail() { echo "slurm-cluster: $*" >&2; exit 1; }

port_in_use() { ss -Hltn "sport = :$1" 2>/dev/null | grep -q .; }

start() {
  [ "$(id -u)" -eq 0 ] || fail "needs root (slurmd runs jobs as any user; apt-get installs the packages)"
  if [ -s "$dir/pids" ]; then fail "$dir/pids exists: a cluster of this folder may be running (stop it first)"; fi
  if ! command -v slurmctld > /dev/null || ! command -v munged > /dev/null; then
    echo "slurm-cluster: installing slurm-wlm and munge" >&2
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends slurm-wlm munge iproute2 > /dev/null \
      || fail "apt-get install slurm-wlm munge failed"
  fi
  for p in "$ctld_port" "$slurmd_port"; do
    port_in_use "$p" && fail "port $p is in use (another Slurm?); set SLURMCTLD_PORT / SLURMD_PORT"
  done
  local host cpus memory
  host=$(hostname -s)
  cpus=$(nproc)
  memory=$(awk '/MemTotal/ {print int($2 / 1024 * 0.9)}' /proc/meminfo)
  # a new cluster starts empty: no job of an earlier one comes back from its saved state
  rm -rf "$dir/state" "$dir/spool"
  mkdir -p "$dir/state" "$dir/spool"
  : > "$dir/pids"
  # from here on, a failure stops what was started before it reports
  abort() { stop > /dev/null 2>&1; fail "$@"; }
  cat > "$dir/slurm.conf" <<CONF
ClusterName=gr
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
KillWait=5
OverTimeLimit=0
NodeName=$host CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  echo "export SLURM_CONF=$dir/slurm.conf" > "$dir/env"
  # munge: its own socket folder, as its own user, unless one already answers
  if ! munge -n > /dev/null 2>&1; then
    [ -s /etc/munge/munge.key ] || abort "/etc/munge/munge.key is missing (reinstall munge)"
    mkdir -p /run/munge && chown munge:munge /run/munge
    runuser -u munge -- /usr/sbin/munged || abort "munged did not start"
    sleep 0.5
    [ -s /run/munge/munged.pid ] && cat /run/munge/munged.pid >> "$dir/pids"
    munge -n > /dev/null 2>&1 || abort "munged runs but does not answer"
  fi
  slurmctld -f "$dir/slurm.conf" || abort "slurmctld did not start: $(tail -3 "$dir/slurmctld.log" 2>/dev/null)"
  for _ in $(seq 50); do [ -s "$dir/slurmctld.pid" ] && break; sleep 0.1; done
  cat "$dir/slurmctld.pid" >> "$dir/pids"
  slurmd -f "$dir/slurm.conf" || abort "slurmd did not start: $(tail -3 "$dir/slurmd.log" 2>/dev/null)"
  for _ in $(seq 50); do [ -s "$dir/slurmd.pid" ] && break; sleep 0.1; done
  cat "$dir/slurmd.pid" >> "$dir/pids"
  local waited=0
  until [ "$(SLURM_CONF=$dir/slurm.conf sinfo -h -o %T 2>/dev/null)" = "idle" ]; do
    waited=$((waited + 1))
    if [ "$waited" -gt 60 ]; then
      abort "the node is not idle after 30 s: $(SLURM_CONF=$dir/slurm.conf sinfo -h 2>&1 | head -2); $(tail -2 "$dir/slurmctld.log")"
    fi
    sleep 0.5
  done
  echo "slurm-cluster: node $host idle ($cpus CPUs) after $((waited / 2)) s; . $dir/env to use it" >&2
}

stop() {
  [ -f "$dir/pids" ] || { echo "slurm-cluster: nothing started in $dir" >&2; return 0; }
  local pid
  # slurmd, slurmctld, then munged: the reverse of their start
  for pid in $(tac "$dir/pids"); do
    kill "$pid" 2> /dev/null || true
    for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2> /dev/null || true
  done
  rm -f "$dir/pids"
  echo "slurm-cluster: stopped what $dir/pids listed" >&2
}

case "$action" in
  start) start ;;
  stop) stop ;;
  status) SLURM_CONF=$dir/slurm.conf sinfo ;;
  *) sed -n '2,10p' "$0" >&2; exit 2 ;;
esac
