#!/usr/bin/env bash
# A throw-away single-node Slurm cluster on this machine, for the tests and
# for trying the scripts/slurm/ recipes without a real cluster: munged,
# slurmctld and slurmd in the foreground (as background processes), with their
# key, configuration, state, spool and logs all in DIR, on free ports.
# Needs Debian's slurm-wlm and munge; installs nothing. Run as root (slurmd
# starts jobs as their users).
#
#   scripts/slurm/local_cluster.sh start DIR [CPUS]   # prints: export SLURM_CONF=DIR/slurm.conf
#   scripts/slurm/local_cluster.sh stop DIR           # stops exactly the daemons start started
#
# start exits 0 when the node is idle and accepts jobs, 1 otherwise (the
# reason and the last log lines on stderr; the daemons are stopped then).
set -uo pipefail

die() { echo "local_cluster: $*" >&2; exit 1; }

stop() {
  local dir=$1 p
  for name in slurmd slurmctld munged; do
    [ -s "$dir/$name.pid.own" ] || continue
    p=$(cat "$dir/$name.pid.own")
    kill "$p" 2>/dev/null
    for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$p" 2>/dev/null
    rm -f "$dir/$name.pid.own"
  done
  return 0
}

free_port() {
  /usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

logs() {
  local dir=$1
  for f in munged slurmctld slurmd; do
    [ -s "$dir/$f.log" ] && { echo "--- $dir/$f.log (last lines)"; tail -n 15 "$dir/$f.log"; }
  done >&2
}

start() {
  local dir=$1 cpus=${2:-2}
  for b in munged slurmctld slurmd sbatch sinfo scontrol; do
    command -v "$b" >/dev/null || die "no $b (Debian: apt-get install slurm-wlm munge)"
  done
  [ "$(id -u)" -eq 0 ] || die "run as root (slurmd starts the jobs as their users)"
  mkdir -p "$dir/state" "$dir/spool" "$dir/munge" || die "cannot make $dir"
  dir=$(cd "$dir" && pwd)
  chmod 700 "$dir/munge"
  # munged: a fresh key and its own socket (slurm.conf's AuthInfo names it).
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1 count=1024 status=none && chmod 400 "$dir/munge/munge.key"
  munged -F --force --key-file "$dir/munge/munge.key" --socket "$dir/munge/munge.sock" \
    --pid-file "$dir/munge/munged.pid" --seed-file "$dir/munge/munge.seed" --log-file "$dir/munged.log" \
    >>"$dir/munged.log" 2>&1 &
  echo $! >"$dir/munged.pid.own"
  for _ in $(seq 50); do [ -S "$dir/munge/munge.sock" ] && break; sleep 0.1; done
  [ -S "$dir/munge/munge.sock" ] || { logs "$dir"; stop "$dir"; die "munged did not start"; }
  local host=psp-node1 ctl_port slurmd_port
  ctl_port=$(free_port); slurmd_port=$(free_port)
  cat >"$dir/slurm.conf" <<CONF
# A single-node test cluster (scripts/slurm/local_cluster.sh): no cgroups,
# no accounting, everything in $dir.
ClusterName=psp-local
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctl_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.sock
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
SlurmdTimeout=30
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 NodeHostname=$host CPUs=$cpus RealMemory=1024 State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
CONF
  export SLURM_CONF=$dir/slurm.conf
  slurmctld -D -i -f "$dir/slurm.conf" >>"$dir/slurmctld.out" 2>&1 &
  echo $! >"$dir/slurmctld.pid.own"
  slurmd -D -f "$dir/slurm.conf" -N "$host" >>"$dir/slurmd.out" 2>&1 &
  echo $! >"$dir/slurmd.pid.own"
  local state=""
  for _ in $(seq 120); do
    state=$(sinfo -h -n "$host" -o %T 2>/dev/null)
    case "$state" in idle*) echo "export SLURM_CONF=$dir/slurm.conf"; return 0 ;; esac
    for name in slurmctld slurmd; do
      kill -0 "$(cat "$dir/$name.pid.own")" 2>/dev/null || {
        cat "$dir/$name.out" >&2; logs "$dir"; stop "$dir"; die "$name exited at start"; }
    done
    sleep 0.25
  done
  logs "$dir"; stop "$dir"; die "the node did not become idle in 30 s (state: ${state:-none})"
}

case "${1:-}" in
  start) [ $# -ge 2 ] || die "usage: $0 start DIR [CPUS]"; start "$2" "${3:-2}" ;;
  stop) [ $# -eq 2 ] || die "usage: $0 stop DIR"; stop "$2" ;;
  *) die "usage: $0 start DIR [CPUS] | stop DIR" ;;
esac
