#!/usr/bin/env bash
# A one-node Slurm cluster for the farm tests, from Debian's slurm-wlm 22.05
# and munge, as root and without systemd; nothing under /etc:
#   cluster.sh start DIR     prints "export SLURM_CONF=DIR/slurm.conf" once the node is idle
#   cluster.sh stop DIR      stops the daemons by their PIDs
# A private munge key and socket (munged needs execute permission on every
# parent folder of its socket), its own slurm.conf, proctrack/linuxproc,
# task/none, jobcomp/filetxt (no accounting database), and
# DependencyParameters=kill_invalid_depend (22.05's key; the SchedulerParameters
# spelling is ignored, and an afterok job on a failed one then waits forever).
set -euo pipefail
cmd="${1:?start|stop}" dir="${2:?DIR}"

stop() {
  for d in slurmd slurmctld munged; do
    [ -f "$dir/$d.pid" ] || continue
    pid="$(cat "$dir/$d.pid")"
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
    rm -f "$dir/$d.pid"
  done
}

if [ "$cmd" = stop ]; then stop; exit 0; fi
[ "$(id -u)" -eq 0 ] || { echo "cluster.sh: the test cluster runs as root" >&2; exit 1; }
mkdir -p "$dir"/{munge,state,spool}
dir="$(cd "$dir" && pwd -P)"
# munged: execute permission on every parent of its socket
p="$dir"; while [ "$p" != / ]; do chmod o+x "$p" 2>/dev/null || true; p="$(dirname "$p")"; done
chmod 755 "$dir/munge"
dd if=/dev/urandom of="$dir/munge.key" bs=1024 count=1 2>/dev/null
chmod 400 "$dir/munge.key"
munged --force --key-file="$dir/munge.key" --socket="$dir/munge/munge.socket" --pid-file="$dir/munged.pid" \
       --log-file="$dir/munged.log" --seed-file="$dir/munged.seed"
port() { python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
host="$(hostname -s)"
cpus="$(nproc)"
mem="$(awk '/MemTotal/ { print int($2 / 1024 * 0.8) }' /proc/meminfo)"
cat > "$dir/slurm.conf" <<CONF
ClusterName=posetweentest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$(port)
SlurmdPort=$(port)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobCompType=jobcomp/filetxt
JobCompLoc=$dir/jobcomp.txt
AccountingStorageType=accounting_storage/none
DependencyParameters=kill_invalid_depend
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
MinJobAge=3600
KillWait=15
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$dir/slurm.conf"
slurmctld -c
slurmd
for _ in $(seq 100); do
  state="$(sinfo -h -o %t 2>/dev/null || true)"
  [ "$state" = idle ] && { echo "export SLURM_CONF=$SLURM_CONF"; exit 0; }
  sleep 0.2
done
echo "cluster.sh: the node did not come up (state '${state:-none}'); see $dir/*.log" >&2
stop
exit 1
