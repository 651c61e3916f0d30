#!/bin/bash
# Proves `ccsim sweep --emit slurm` on a real Slurm: installs Debian's slurm-wlm and munge if missing, starts a
# one-node cluster for this host (munged, slurmctld, slurmd run directly: no systemd), submits a small campaign
# (8 runs of a short scenario in 4 shards) through the emitted sbatch scripts, waits for the array and the dependent
# merge, and checks the merged result against a local `ccsim sweep` of the same campaign (results.csv without its
# timing columns, campaign.json without "execution"). Cleans up the daemons and the temporary directory on exit.
#
#   scripts/slurm-local.sh [CCSIM]        CCSIM: the ccsim executable (default build/app/ccsim)
#
# Needs root (apt-get, the daemons). Not run in CI. docs/campaigns.md, "Slurm", has a recorded run.
set -euo pipefail
cd "$(dirname "$0")/.."
CCSIM=$(readlink -f "${1:-${CCSIM:-build/app/ccsim}}")
[ -x "$CCSIM" ] || { echo "slurm-local: no ccsim executable at $CCSIM (build first)" >&2; exit 2; }

if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  echo "slurm-local: installing slurm-wlm and munge"
  DEBIAN_FRONTEND=noninteractive apt-get install -y slurm-wlm munge >/dev/null
fi

WORK=$(mktemp -d /tmp/ccsim-slurm.XXXXXX)
PIDS=()
cleanup() {
  local rc=$?
  for pidfile in "$WORK/slurmd.pid" "$WORK/slurmctld.pid"; do
    [ -s "$pidfile" ] && kill "$(cat "$pidfile")" 2>/dev/null || true
  done
  for p in "${PIDS[@]}"; do kill "$p" 2>/dev/null || true; done
  sleep 1
  rm -rf "$WORK"
  exit $rc
}
trap cleanup EXIT INT TERM

HOST=$(hostname -s)
CPUS=$(nproc)
export SLURM_CONF="$WORK/slurm.conf"
mkdir -p "$WORK/state" "$WORK/spool"

# munge: reuse a running munged (the default socket), else start one as the munge user.
if ! munge -n </dev/null >/dev/null 2>&1; then
  [ -s /etc/munge/munge.key ] || { mungekey --create --force 2>/dev/null || create-munge-key -f; chown munge:munge /etc/munge/munge.key; }
  mkdir -p /run/munge /var/log/munge /var/lib/munge && chown munge:munge /run/munge /var/log/munge /var/lib/munge
  runuser -u munge -- /usr/sbin/munged --pid-file=/run/munge/ccsim-slurm-local.pid
  sleep 1
  PIDS+=("$(cat /run/munge/ccsim-slurm-local.pid)")
  munge -n </dev/null | unmunge >/dev/null
fi

cat >"$SLURM_CONF" <<CONF
ClusterName=ccsimlocal
SlurmctldHost=$HOST
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
SlurmctldPort=6817
SlurmdPort=6818
StateSaveLocation=$WORK/state
SlurmdSpoolDir=$WORK/spool
SlurmctldPidFile=$WORK/slurmctld.pid
SlurmdPidFile=$WORK/slurmd.pid
SlurmctldLogFile=$WORK/slurmctld.log
SlurmdLogFile=$WORK/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
MinJobAge=600
NodeName=$HOST CPUs=$CPUS State=UNKNOWN
PartitionName=local Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
CONF

slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 60); do
  state=$(sinfo -h -N -o %t 2>/dev/null | head -1 || true)
  [ "$state" = idle ] && break
  sleep 1
done
sinfo
[ "$state" = idle ] || { echo "slurm-local: the node did not come up ($state)"; tail -20 "$WORK/slurmd.log" "$WORK/slurmctld.log"; exit 1; }

# The campaign: 8 runs of a 1 s joint_pd run (scenarios/tests/smoke.yaml shortened), dispersed, in 4 shards.
cat >"$WORK/short.yaml" <<YAML
extends: $PWD/scenarios/tests/smoke.yaml
simulation: {duration_s: 1.0}
trajectory: {duration_s: 1.0}
YAML
cat >"$WORK/campaign.yaml" <<YAML
base: short.yaml
runs: 8
seed: 4
dispersions:
  controller.joint_pd.natural_frequency_radps: {uniform: {min: 3, max: 5}}
  system.base.mass_kg: {uniform: {min: 0.9, max: 1.1}, relative: true}
  simulation.seed: per_run
criteria:
  - joints.max_tracking_error_deg < 35   # the joint PD at 3-5 rad/s lags its 1 s path by 19-31 deg
  - contact.losses == 0
YAML

"$CCSIM" sweep "$WORK/campaign.yaml" --emit slurm --shards 4 --jobs 1 --out "$WORK/slurm"
echo "--- sweep.sbatch"; cat "$WORK/slurm/sweep.sbatch"
echo "--- submit"
submitted=$("$WORK/slurm/submit.sh")
echo "$submitted"
array=$(echo "$submitted" | sed -n 's/^array job \([0-9]*\), merge job \([0-9]*\).*/\1/p')
merge=$(echo "$submitted" | sed -n 's/^array job \([0-9]*\), merge job \([0-9]*\).*/\2/p')
echo "merge job $merge while queued: $(scontrol show job "$merge" | grep -o 'JobState=[A-Z]* Reason=[A-Za-z]*') $(scontrol show job "$merge" | grep -o 'Dependency=[^ ]*')"
for _ in $(seq 600); do
  [ -z "$(squeue -h -j "$array,$merge" 2>/dev/null)" ] && break
  sleep 1
done
echo "--- jobs"
for j in "$array" "$merge"; do
  scontrol show job "$j" | grep -E "JobId=|JobState=|Dependency=" | sed 's/^ *//'
done
echo "--- logs"; tail -n +1 "$WORK"/slurm/logs/*.log || true

"$CCSIM" sweep "$WORK/campaign.yaml" --out "$WORK/local" --jobs 2 --quiet
untimed_csv() { awk -F, 'BEGIN { OFS = "," } { NF -= 3; print }' "$1"; }
unexecuted_json() { awk '/^  "execution": \{/ { skip = 1; next } skip && /^  \}/ { skip = 0; next } !skip' "$1"; }
echo "--- merged results.csv (without timing columns)"
untimed_csv "$WORK/slurm/merged/results.csv" | cut -c1-160
if diff <(untimed_csv "$WORK/slurm/merged/results.csv") <(untimed_csv "$WORK/local/results.csv") &&
   diff <(unexecuted_json "$WORK/slurm/merged/campaign.json") <(unexecuted_json "$WORK/local/campaign.json"); then
  echo "slurm-local: OK: the Slurm campaign (4 array tasks + dependent merge) equals the local one"
else
  echo "slurm-local: MISMATCH between the Slurm and the local campaign"
  exit 1
fi
