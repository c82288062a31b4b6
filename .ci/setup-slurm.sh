#!/usr/bin/env bash
# A single-node Slurm cluster on this machine for tests/sweep_slurm_array.rs: installs
# slurm-wlm and munge (Debian), writes /etc/slurm/slurm.conf for the node `localhost`, creates
# a munge key and starts munged, slurmctld and slurmd. Idempotent: running daemons are kept
# when the configuration did not change and restarted when it did; state left by an earlier
# run (spool directories, a drained node) is reused or resumed. Needs root.
set -euo pipefail

if ! command -v sbatch >/dev/null || ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq slurm-wlm munge >/dev/null
fi

# munge: one key shared by the controller and the node daemon (the same machine).
install -d -o munge -g munge -m 0700 /etc/munge /var/lib/munge /var/log/munge
install -d -o munge -g munge -m 0755 /run/munge
if [ ! -s /etc/munge/munge.key ]; then
  mungekey --create --keyfile=/etc/munge/munge.key
fi
chown munge:munge /etc/munge/munge.key
chmod 0400 /etc/munge/munge.key
if ! munge -n </dev/null 2>/dev/null | unmunge >/dev/null 2>&1; then
  rm -f /run/munge/munged.pid
  runuser -u munge -- /usr/sbin/munged
  for _ in $(seq 50); do munge -n </dev/null 2>/dev/null | unmunge >/dev/null 2>&1 && break; sleep 0.1; done
fi

# slurm.conf for one node with this machine's CPUs and memory (as slurmd detects them).
cpus=$(nproc)
mem=$(slurmd -C | sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p' | head -n 1)
install -d -m 0755 /etc/slurm /var/spool/slurmctld /var/spool/slurmd /var/log/slurm
conf=$(cat <<EOF
# Written by .ci/setup-slurm.sh (shipice CI): a single-node cluster on localhost.
ClusterName=shipice-ci
SlurmctldHost=localhost
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=/var/spool/slurmctld
SlurmdSpoolDir=/var/spool/slurmd
SlurmctldPidFile=/run/slurmctld.pid
SlurmdPidFile=/run/slurmd.pid
SlurmctldLogFile=/var/log/slurm/slurmctld.log
SlurmdLogFile=/var/log/slurm/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
SchedulerType=sched/backfill
# Quick turnaround for short test jobs: a throttled array's next task starts within a second
# (not at the next 30 s backfill pass), and with MinJobAge this small, sbatch --wait polls
# every 2 s instead of backing off to 32 s.
SchedulerParameters=bf_interval=1,sched_interval=1
MinJobAge=4
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
NodeName=localhost CPUs=${cpus} RealMemory=${mem} State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
)
changed=0
if [ ! -f /etc/slurm/slurm.conf ] || [ "$(cat /etc/slurm/slurm.conf)" != "$conf" ]; then
  printf '%s\n' "$conf" >/etc/slurm/slurm.conf
  changed=1
fi

# A daemon is running when its pid file names a live process of that name.
running() { [ -f "/run/$1.pid" ] && [ "$(ps -o comm= -p "$(cat "/run/$1.pid")" 2>/dev/null)" = "$1" ]; }
stop() {
  if running "$1"; then
    local pid; pid=$(cat "/run/$1.pid")
    kill "$pid"
    for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  fi
}
if [ "$changed" = 1 ]; then stop slurmd; stop slurmctld; fi
running slurmctld || /usr/sbin/slurmctld
running slurmd || /usr/sbin/slurmd -N localhost

# Wait for the node; resume it if an earlier run left it down or drained.
for i in $(seq 100); do
  state=$(sinfo -h -n localhost -o %T 2>/dev/null | head -n 1 || true)
  case "$state" in
    idle*|mixed*|allocated*) break ;;
    down*|drain*|fail*) scontrol update NodeName=localhost State=RESUME || true ;;
  esac
  [ "$i" = 100 ] && { echo "slurm node not ready (state '$state'); see /var/log/slurm/"; exit 1; }
  sleep 0.2
done
echo "slurm $(sinfo --version | cut -d' ' -f2): node localhost $state, $cpus CPUs, ${mem} MB"
