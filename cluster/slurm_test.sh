#!/usr/bin/env bash
# slurm_test.sh SOURCE BUILD [VV_SLURM_OPTIONS...]: the CTest test slurm.quick_tier. Starts a private
# single-node Slurm (local_slurm.sh), submits the quick tier's cases through ./vv report --slurm into
# a results folder of its own, waits, and requires the results to be those of a local run: the audit
# against the accepted baseline with nothing beyond tolerance and nothing vanished, and no failed job.
# Options after BUILD replace the default selection (--label quick), e.g. --label quick -R 'mms' for
# a subset (then the audit's "vanished" cases, the ones not selected, are not a failure).
# Exit 77 (SKIP_RETURN_CODE) where Slurm cannot run. VV_SLURM_TEST_KEEP=1 keeps the work folder.
set -euo pipefail
src="$1"; build="$2"; shift 2
selection=("$@")
(( ${#selection[@]} )) || selection=(--label quick)
work="$(mktemp -d "${TMPDIR:-/tmp}/vv-slurm-test.XXXXXX")"
status=0
cleanup() {
  "$src/cluster/local_slurm.sh" stop "$work/slurm" || true
  if [[ "${VV_SLURM_TEST_KEEP:-0}" == 1 || $status -ne 0 ]]; then echo "slurm test: work folder kept: $work"
  else rm -rf "$work"; fi
}
trap cleanup EXIT
trap 'status=130; exit 130' INT TERM

rc=0
"$src/cluster/local_slurm.sh" start "$work/slurm" > "$work/env.sh" || rc=$?
if (( rc == 77 )); then exit 77; fi
if (( rc != 0 )); then echo "SKIP: the local Slurm did not start (exit $rc)"; exit 77; fi
# shellcheck disable=SC1091
source "$work/env.sh"
echo "slurm test: local Slurm up ($SLURM_CONF): $(sinfo -h -o '%P %D node(s) %c cpus %T')"

results="$work/results"
t0=$(date +%s)
VV_BUILD_DIR="$build" "$src/vv" report --slurm --no-build --results "$results" --wait "${selection[@]}" || status=$?
t1=$(date +%s)
echo "slurm test: every job ended $(( t1 - t0 )) s after the submission (status $status)"

# What each job cost: the test's own run time (state files) against the job's run time in Slurm.
cases=0; test_s=0
for f in "$results"/slurm/state/*.json; do
  e=$(grep -o '"elapsed_s": [0-9]*' "$f" | grep -o '[0-9]*$' || true)
  [[ -n "$e" ]] || continue
  cases=$(( cases + 1 )); test_s=$(( test_s + e ))
done
echo "slurm test: $cases tests ran in jobs, $test_s s of test time in all"

# A subset leaves the unselected cases "vanished" for the audit; nothing may move beyond tolerance.
whole=0
[[ " ${selection[*]} " == " --label quick " ]] && whole=1
audit_rc=0
"$build/reports/vv_audit" --results "$results" --baseline "$src/data/baseline/baseline.json" --tier quick \
  > "$work/audit.txt" || audit_rc=$?
if (( whole )); then cat "$work/audit.txt"; else grep -E '^(metrics:|audit:)' "$work/audit.txt"; fi
grep -q ", 0 beyond tolerance," "$work/audit.txt" || { echo "FAIL: metrics moved beyond tolerance under Slurm"; status=1; }
if (( whole && audit_rc != 0 )); then echo "FAIL: the audit of the Slurm results failed (exit $audit_rc)"; status=1; fi
(( whole )) || echo "slurm test: a subset (${selection[*]}): cases not selected count as vanished, not as a failure"
if (( status == 0 )); then echo "slurm test: PASS"; else echo "slurm test: FAIL"; fi
exit $status
