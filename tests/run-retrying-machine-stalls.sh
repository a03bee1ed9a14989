#!/usr/bin/env bash
# Runs one test and runs it again when it failed after a machine stall.
#   tests/run-retrying-machine-stalls.sh <attempts> <test command> [arguments...]
#
# The tests on the virtual rig run the drives, the IO board and the plant in real-time threads on the
# same PC as the product. A PC, or a virtual machine's host, that stops running them for 100 ms or more
# makes the simulated drives run on old commands, and the motion controller then stops on a following
# error or a drive's watchdog: correct behaviour, but a verdict on the machine, not on the code. The rig
# says when that happened: a warning starting "machine stall:" (core/headless/rig_stall_watch.h).
#
# Policy: a failed attempt whose output has that warning is inconclusive. The QtTest functions that
# failed run again (the whole command when the output names none), up to <attempts> runs in all. A failure
# without a machine stall fails at once; so does the last attempt. Each rerun is printed and, when
# DELTAPICK_RETRY_LOG names a file, appended to it (CI prints that file: every rerun is counted).
set -uo pipefail

if [ $# -lt 2 ]; then
  echo "usage: $0 <attempts> <test command> [arguments...]" >&2
  exit 2
fi
attempts=$1
shift
case $attempts in
  ''|*[!0-9]*|0) echo "run-retrying-machine-stalls: <attempts> must be a whole number > 0, not '$attempts'" >&2; exit 2 ;;
esac

out=$(mktemp)
child=
cleanup() { rm -f "$out"; }
interrupted() {
  # ctest's timeout: stop the test too, and show what it printed so far.
  [ -n "$child" ] && kill -TERM "$child" 2>/dev/null
  cat "$out"
  cleanup
  exit 143
}
trap interrupted TERM INT
trap cleanup EXIT

name=$(basename "$1")
extra=()
rc=1
for (( attempt = 1; attempt <= attempts; ++attempt )); do
  "$@" "${extra[@]}" >"$out" 2>&1 &
  child=$!
  wait "$child"
  rc=$?
  child=
  cat "$out"
  [ "$rc" -eq 0 ] && break
  stall=$(grep -m 1 -o 'machine stall: .*' "$out")
  if [ -z "$stall" ] || [ "$attempt" -eq "$attempts" ]; then
    break
  fi
  # QtTest prints "FAIL!  : TestClass::function(data tag) ..." per failure; rerun those functions.
  mapfile -t failed < <(grep -oE '^FAIL!  : [A-Za-z_][A-Za-z0-9_]*::[A-Za-z_][A-Za-z0-9_]*' "$out" | sed 's/.*:://' | sort -u)
  extra=()
  for f in "${failed[@]}"; do
    case $f in
      initTestCase|cleanupTestCase) extra=(); break ;; # the whole test case again
      *) extra+=("$f") ;;
    esac
  done
  what=${extra[*]:-the whole test}
  line="$name: attempt $attempt of $attempts failed (exit $rc) after a ${stall%%:*}; running again: $what"
  echo "run-retrying-machine-stalls: $line"
  echo "run-retrying-machine-stalls:   the rig said: $stall"
  if [ -n "${DELTAPICK_RETRY_LOG:-}" ]; then
    printf '%s %s\n' "$(date -u +%FT%TZ)" "$line" >>"$DELTAPICK_RETRY_LOG"
  fi
done
exit "$rc"
