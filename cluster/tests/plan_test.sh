#!/usr/bin/env bash
# cli.vv_slurm_plan: the jobs vv_slurm plans from a fabricated CTest list (ctest_list.json), a dry run
# without a scheduler. A family NAME_NN is one array, its checks an array after it, the gather after
# the family, the report (fixture cleanup) after every run and check; PROCESSORS gives the cpus, TIMEOUT the
# limit (+1 min); unit tests are left out; --points N rebuilds the family with N elements; bad options
# name the option and the allowed values (exit 2).
set -euo pipefail
exe="$1"; list="$2"
plan() { "$exe" submit --ctest-json "$list" --dry-run "$@"; }
fail() { echo "FAIL: $*" >&2; exit 1; }
out="$(plan --label full)"; echo "$out"
grep -qF "'--job-name=vv:pt_[00-01].run' '--cpus-per-task=2' '--ntasks=1' '--nodes=1' '--time=11'" <<<"$out" || fail "run array"
grep -qF "'--array=0,1'" <<<"$out" || fail "array indices"
grep -F "'--job-name=vv:pt_[00-01].check'" <<<"$out" | grep -qF "'--dependency=afterany:<pt_[00-01].run>'" || fail "checks after runs"
grep -F "'--job-name=vv:gather.run'" <<<"$out" | grep -qF "'--dependency=afterany:<pt_[00-01].run>'" || fail "gather after the family"
grep -F "'--job-name=vv:report'" <<<"$out" | grep -qF "afterany:<pt_[00-01].run>:<pt_[00-01].check>:<gather.run>'" \
  || fail "report after every run and check"
grep -qF "unit_a" <<<"$out" && fail "a unit test was planned"
grep -qF "6 tests in 4 jobs (2 arrays)" <<<"$out" || fail "job count"
out="$(plan --label full --points 3 --threads 1 --time 5)"; echo "$out"
grep -qF "'--cpus-per-task=1' '--ntasks=1' '--nodes=1' '--time=5'" <<<"$out" || fail "--threads/--time"
grep -qF "'--array=0,1,2'" <<<"$out" || fail "--points 3 array"
grep -qF "pt_02.run: '/bin/echo' '--case' 'pt_02' '--results' '/r' '--sample' '2' '--points' '3'" <<<"$out" || fail "element 2"
grep -qF "gather.run: '/bin/echo' '--case' 'gather' '--results' '/r' '--points' '3'" <<<"$out" || fail "gather --points"
grep -qF "pt_02.check: '/bin/true' '/r/pt_02.json'" <<<"$out" || fail "check of element 2"
grep -qE "pt_00.check: '/bin/true' '/r/pt_00.json'$" <<<"$out" || fail "check of element 0 (an old element's name)"
out="$(plan --label full --results /elsewhere)"
grep -qF "pt_00.run: '/bin/echo' '--case' 'pt_00' '--results' '/elsewhere'" <<<"$out" || fail "--results rewrite"
grep -qF "report: '/bin/echo' '--results' '/elsewhere' '--out' '/elsewhere/report'" <<<"$out" || fail "report dir"
bad() {  # OPTIONS... -- MESSAGE
  local msg="${*: -1}" rc=0 err
  err="$(plan "${@:1:$#-1}" 2>&1 >/dev/null)" || rc=$?
  echo "$err" | head -1
  [[ $rc -eq 2 ]] || fail "exit $rc for ${*:1:$#-1}"
  grep -qF -- "$msg" <<<"$err" || fail "message for ${*:1:$#-1}"
}
bad --time 0 "--time '0': an integer in [1, 525600]"
bad --threads x "--threads 'x': an integer in [1, 4096]"
bad --label '(' "--label '(': not a regular expression"
bad --label nothing "--label 'nothing': no test selected"
bad --frobnicate "unknown option '--frobnicate'"
echo "plan test: PASS"
