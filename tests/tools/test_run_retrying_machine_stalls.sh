#!/usr/bin/env bash
# The retry policy of tests/run-retrying-machine-stalls.sh, on stand-in test commands: a pass passes
# once; a failure without a machine stall fails at once; a failure after one runs the failed QtTest
# functions again, is counted in DELTAPICK_RETRY_LOG, and still fails when every attempt fails.
set -uo pipefail
wrapper=$(cd "$(dirname "$0")/.." && pwd)/run-retrying-machine-stalls.sh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
check() { # description, condition (0 = holds)
  if [ "$2" -eq 0 ]; then echo "PASS   : $1"; else echo "FAIL!  : $1"; failures=$((failures + 1)); fi
}

# A stand-in QtTest executable: it records its arguments and fails the functions named in $work/fail,
# after a machine stall when $work/stall exists; each run removes the first line of $work/plan, which
# says what that run does ("pass", "fail", "stall-fail").
cat >"$work/fake_test" <<'SH'
#!/usr/bin/env bash
work=$(dirname "$0")
echo "$*" >>"$work/calls"
step=$(head -n 1 "$work/plan"); sed -i 1d "$work/plan"
echo "********* Start testing of TestFake *********"
echo "PASS   : TestFake::initTestCase()"
case $step in
  pass) echo "PASS   : TestFake::moves()"; exit 0 ;;
  fail) echo "FAIL!  : TestFake::moves() 'x' returned FALSE. ()"; exit 1 ;;
  stall-fail) echo "QWARN  : TestFake::moves() deltapick.rig: machine stall: this PC did not run the virtual rig's plant thread (SCHED_FIFO) for 143 ms."
              echo "FAIL!  : TestFake::moves() 'x' returned FALSE. ()"
              echo "FAIL!  : TestFake::holds(row 1) 'y' returned FALSE. ()"; exit 1 ;;
  crash-after-stall) echo "machine stall: this PC did not run the virtual rig's plant thread (normal scheduling) for 90 ms."; exit 134 ;;
esac
SH
chmod +x "$work/fake_test"
run() { # plan..., then runs the wrapper with 3 attempts; sets rc and calls
  printf '%s\n' "$@" >"$work/plan"
  rm -f "$work/calls" "$work/retries"
  DELTAPICK_RETRY_LOG="$work/retries" "$wrapper" 3 "$work/fake_test" >"$work/output" 2>&1
  rc=$?
  calls=$(wc -l <"$work/calls")
}

run pass
check "a passing test runs once and passes" $(( rc != 0 || calls != 1 ))
check "a passing test is not counted as a rerun" $([ ! -e "$work/retries" ]; echo $?)

run fail pass
check "a failure without a machine stall fails at once (rc $rc, $calls runs)" $(( rc == 0 || calls != 1 ))

run stall-fail pass
check "a failure after a machine stall runs again and passes (rc $rc, $calls runs)" $(( rc != 0 || calls != 2 ))
check "the rerun runs only the failed functions" $([ "$(sed -n 2p "$work/calls")" = "holds moves" ]; echo $?)
check "the rerun is counted" $([ "$(wc -l <"$work/retries")" -eq 1 ] && grep -q "attempt 1 of 3 failed (exit 1) after a machine stall; running again: holds moves" "$work/retries"; echo $?)
check "the rerun is printed with what the rig said" $(grep -q "the rig said: machine stall: this PC did not run" "$work/output"; echo $?)

run stall-fail stall-fail stall-fail pass
check "every attempt failing after a stall still fails (rc $rc, $calls runs)" $(( rc == 0 || calls != 3 ))

run stall-fail fail pass
check "a rerun that fails without a stall fails (rc $rc, $calls runs)" $(( rc == 0 || calls != 2 ))

run crash-after-stall pass
check "a crash after a stall reruns the whole test (rc $rc, $calls runs)" $(( rc != 0 || calls != 2 ))
check "the whole test: no function names" $([ -z "$(sed -n 2p "$work/calls")" ]; echo $?)

"$wrapper" 0 true >/dev/null 2>&1
check "zero attempts is a usage error" $(( $? != 2 ))

echo "Totals: $failures failed"
[ "$failures" -eq 0 ]
