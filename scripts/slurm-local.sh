#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, for the tests of `cosim sweep --backend slurm`:
# munged, slurmctld and slurmd on localhost, 2 CPUs, one partition ("local"), all
# configured and kept under one directory (COSIM_SLURM_DIR, default
# ${TMPDIR:-/tmp}/cosim-slurm-UID). Run as root (slurmd starts the jobs' processes).
#
#   scripts/slurm-local.sh start    configure and start (nothing is done if already up)
#   scripts/slurm-local.sh status   exit 0 if the cluster answers (prints sinfo)
#   scripts/slurm-local.sh env      print SLURM_CONF=... for the clients
#   scripts/slurm-local.sh stop     stop the daemons this script started, by their PID
#
# Clients (sbatch, squeue, cosim) find the cluster through SLURM_CONF; its munge socket
# is named in slurm.conf, so nothing of the machine's own /etc/slurm or /run/munge is used.
set -euo pipefail

dir=${COSIM_SLURM_DIR:-${TMPDIR:-/tmp}/cosim-slurm-$(id -u)}
conf=$dir/slurm.conf
daemons=(munged slurmctld slurmd)

die() { echo "slurm-local: $*" >&2; exit 1; }

# The PID in DIR/NAME.pid, if that process is still the daemon this script started.
live_pid() {
  local name=$1 pid
  [ -s "$dir/$name.pid" ] || return 1
  pid=$(cat "$dir/$name.pid")
  [ -r "/proc/$pid/cmdline" ] || return 1
  tr '\0' ' ' < "/proc/$pid/cmdline" | grep -q -- "$name" || return 1
  echo "$pid"
}

answers() { SLURM_CONF=$conf timeout 10 sinfo -h -o '%P %a %D %T' 2>/dev/null | grep -q idle; }

free_port() {
  python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

configure() {
  mkdir -p "$dir"/{munge,state,spool,log}
  chmod 700 "$dir/munge"
  [ -s "$dir/munge/munge.key" ] || { head -c 1024 /dev/urandom > "$dir/munge/munge.key"; chmod 400 "$dir/munge/munge.key"; }
  local host ctld_port d_port mem_mb
  host=$(hostname -s)
  # Most of the machine's memory, so that a --slurm-arg=--mem=... can be met.
  mem_mb=$(awk '/^MemTotal/ { printf "%d", $2 / 1024 * 0.9 }' /proc/meminfo)
  ctld_port=$(free_port)
  d_port=$(free_port)
  cat > "$conf" <<EOF
# Written by scripts/slurm-local.sh: a one-node test cluster.
ClusterName=cosim-local
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$d_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool/slurmd-%n
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
# No cgroups (a container may have none to give), no accounting database: cosim reads
# a finished task's state from squeue while slurmctld keeps it (MinJobAge).
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MinJobAge=600
KillWait=2
MaxArraySize=100001
NodeName=cosim-local NodeHostname=$host NodeAddr=127.0.0.1 CPUs=2 RealMemory=$mem_mb State=UNKNOWN
PartitionName=local Nodes=cosim-local Default=YES MaxTime=INFINITE State=UP
EOF
}

start() {
  [ "$(id -u)" -eq 0 ] || die "run as root (slurmd starts the jobs' processes as their users)"
  for b in munged slurmctld slurmd sinfo sbatch; do
    command -v "$b" > /dev/null || die "no $b: install slurm-wlm and munge (scripts/setup.sh)"
  done
  mkdir -p "$dir"
  exec 9> "$dir/lock"
  flock 9
  if live_pid slurmctld > /dev/null && live_pid slurmd > /dev/null && answers; then
    echo "slurm-local: already running ($conf)"
    return
  fi
  stop_daemons
  # A cluster that is not running starts afresh: state another checkout's cluster saved
  # here (jobs, nodes, ports) once kept this one from coming up ("Unauthorized credential").
  rm -rf "$dir/state" "$dir/spool" "$dir/log"
  configure
  # The daemons must not inherit the lock (munged keeps its descriptors open).
  munged --force --socket="$dir/munge/munge.socket" --key-file="$dir/munge/munge.key" \
    --pid-file="$dir/munged.pid" --log-file="$dir/log/munged.log" --seed-file="$dir/munge/seed" 9>&-
  SLURM_CONF=$conf slurmctld -i 9>&-
  SLURM_CONF=$conf slurmd -N cosim-local 9>&-
  for _ in $(seq 1 60); do
    if answers; then
      echo "slurm-local: running ($conf): $(SLURM_CONF=$conf sinfo -h -o '%P %D node(s) %c CPUs %T')"
      return
    fi
    sleep 0.5
  done
  echo "slurm-local: the cluster did not come up in 30 s; its logs:" >&2
  tail -n 5 "$dir"/log/*.log >&2 || true
  stop_daemons
  exit 1
}

stop_daemons() {
  local name pid
  for name in slurmd slurmctld munged; do
    pid=$(live_pid "$name") || continue
    kill "$pid" 2> /dev/null || true
    for _ in $(seq 1 50); do
      [ -d "/proc/$pid" ] || break
      sleep 0.1
    done
    [ -d "/proc/$pid" ] && kill -9 "$pid" 2> /dev/null || true
    rm -f "$dir/$name.pid"
  done
}

case ${1:-} in
  start) start ;;
  stop)
    [ -d "$dir" ] || exit 0
    exec 9> "$dir/lock"
    flock 9
    stop_daemons
    echo "slurm-local: stopped"
    ;;
  status)
    for d in "${daemons[@]}"; do
      live_pid "$d" > /dev/null || { echo "slurm-local: $d is not running"; exit 1; }
    done
    answers || { echo "slurm-local: the daemons run but sinfo gets no idle node"; exit 1; }
    SLURM_CONF=$conf sinfo
    ;;
  env) echo "SLURM_CONF=$conf" ;;
  *) echo "usage: $0 start|stop|status|env" >&2; exit 2 ;;
esac
