#!/usr/bin/env bash
# local_slurm.sh start DIR | stop DIR: a private single-node Slurm (munged, slurmctld, slurmd on
# localhost, as root) under DIR, for the Slurm test and for trying ./vv report --slurm on one
# machine. Private everything (munge key and socket, slurm.conf, spool, ports), so it neither needs
# nor disturbs a system Slurm. `start` prints the line to export (SLURM_CONF=DIR/slurm.conf).
# Exit 77 when Slurm cannot run here (packages missing, not root, daemons fail): the test's SKIP code.
set -euo pipefail
cmd="${1:-}"; dir="${2:-}"
[[ ( "$cmd" == start || "$cmd" == stop ) && -n "$dir" ]] || { echo "usage: $0 start|stop DIR" >&2; exit 2; }
dir="$(mkdir -p "$dir" && cd "$dir" && pwd)"
skip() { echo "SKIP: $*" >&2; exit 77; }

stop() {
  local f pid
  # Jobs first: slurmstepd and the tests it runs outlive slurmd, so cancel them and let them end.
  if [[ -f "$dir/slurmctld.pid" && -f "$dir/slurm.conf" ]]; then
    SLURM_CONF="$dir/slurm.conf" scancel --quiet --full --user=root 2>/dev/null || true
    for _ in $(seq 60); do
      [[ -z "$(SLURM_CONF="$dir/slurm.conf" squeue -h -o %i 2>/dev/null)" ]] && break
      sleep 0.5
    done
  fi
  for f in slurmd slurmctld munged; do
    [[ -f "$dir/$f.pid" ]] || continue
    pid="$(cat "$dir/$f.pid")"
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
    rm -f "$dir/$f.pid"
  done
}
if [[ "$cmd" == stop ]]; then stop; exit 0; fi

[[ $(id -u) -eq 0 ]] || skip "not root: slurmd and munged run as root here (./vv setup --slurm installs them)"
for p in munged slurmctld slurmd sbatch squeue scontrol; do
  command -v "$p" >/dev/null || skip "$p not found: install the Debian packages slurm-wlm and munge (./vv setup --slurm)"
done
mkdir -p "$dir/spool/ctld" "$dir/spool/d" "$dir/log" "$dir/munge"
chmod 700 "$dir/munge"
[[ -f "$dir/munge/munge.key" ]] || { head -c 1024 /dev/urandom > "$dir/munge/munge.key"; chmod 400 "$dir/munge/munge.key"; }
# Ports off Slurm's defaults (6817/6818): a system Slurm on this machine keeps its own.
base=$(( 16800 + RANDOM % 1000 * 2 ))
cat > "$dir/slurm.conf" <<CONF
ClusterName=vvlocal
SlurmctldHost=localhost
SlurmctldPort=$base
SlurmdPort=$(( base + 1 ))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.sock
StateSaveLocation=$dir/spool/ctld
SlurmdSpoolDir=$dir/spool/d
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
# Finished jobs stay known to slurmctld for 10 min: the collect step asks it why a job ended.
MinJobAge=600
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=local Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$dir/slurm.conf"
munged --force --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.sock" \
  --pid-file="$dir/munged.pid" --log-file="$dir/log/munged.log" --seed-file="$dir/munge/seed" \
  || skip "munged did not start ($dir/log/munged.log)"
slurmctld -i -f "$SLURM_CONF" || { stop; skip "slurmctld did not start ($dir/log/slurmctld.log)"; }
slurmd -N localhost -f "$SLURM_CONF" || { stop; skip "slurmd did not start ($dir/log/slurmd.log)"; }
for _ in $(seq 60); do
  if sinfo -h -o %T 2>/dev/null | grep -qE '^(idle|mixed|allocated)'; then
    echo "export SLURM_CONF=$SLURM_CONF"
    exit 0
  fi
  sleep 1
done
sinfo >&2 || true
tail -5 "$dir/log/slurmctld.log" "$dir/log/slurmd.log" >&2 || true
stop
skip "the local node did not become idle within 60 s"
