#!/usr/bin/env bash
# The soak: `deltapick --headless` on the virtual rig for a given time at 150 mm/s with 1 % of the drives'
# replies CRC-damaged, parts endless. Prints the run's table and JSON summary, then the verdict.
#   packaging/soak/run-soak.sh <deltapick binary> <seconds> [more deltapick options]
# Fails (exit 1) on: a non-zero exit of deltapick (it did not run to the end, e.g. a fault stopped it),
# unsafe_events > 0, an injected fault that did not recover, an end state of Fault/EStop, or resident
# memory grown by more than 10 % between the first sample after the warm-up and the end.
# A fault that followed a machine stall (this PC did not run the rig's real-time threads for > 25 ms, which
# the rig reports) is recovered, as an operator would after reading the alarm, and counted in the verdict
# (--recover-machine-stalls); one that did not recover fails the soak, and so does any other fault.
# Criteria and measured figures: docs/reliability.md "## Soak". Needs python3 for the JSON checks.
set -uo pipefail

if [ $# -lt 2 ]; then
  echo "usage: $0 <deltapick binary> <seconds> [deltapick options]" >&2
  exit 2
fi
bin=$1
seconds=$2
shift 2
case $seconds in
  ''|*[!0-9]*) echo "run-soak: <seconds> must be a whole number of seconds, not '$seconds'" >&2; exit 2 ;;
esac
if [ ! -x "$bin" ]; then
  echo "run-soak: $bin is not an executable" >&2
  exit 2
fi

# Under ASan/UBSan (cmake --preset asan): leaks are reported at exit and fail the run (the third-party
# simavr leak is suppressed, tests/io/lsan-simavr.supp says why); the first undefined behaviour ends it.
repo=$(cd "$(dirname "$0")/../.." && pwd)
# ASan holds freed memory in a quarantine (256 MB by default) that fills for minutes and reads as growth of
# the resident memory; 64 MB fills within the warm-up (the camera alone frees ~27 MB/s).
# ASan also keeps the stack of every allocation and free in its stack depot, which never shrinks. Its
# fast unwinder follows frame pointers, and Debian's Qt, glib and OpenCV are built without them: past
# the first library frame it reads whatever the stack holds, so nearly every stack is new and the
# depot grew by 0.4 MB/s (2.4 million stacks, 132 MB after 330 s: docs/reliability.md). Two frames (the
# allocator's entry and its caller, both read from frames that have a frame pointer) keep it bounded;
# an error's own stack is unaffected (only the "allocated by" / "freed by" stacks are shortened).
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:quarantine_size_mb=64:malloc_context_size=2}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$repo/tests/io/lsan-simavr.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

log=$(mktemp)
trap 'rm -f "$log"' EXIT
# Memory is compared from the end of a warm-up of 20 s, or a twelfth of a long run (an allocator, ASan's
# above all, takes minutes to reach its steady state): 300 s of a one-hour soak.
warmup=$(( seconds / 12 > 20 ? seconds / 12 : 20 ))
QT_QPA_PLATFORM=${QT_QPA_PLATFORM:-offscreen} "$bin" --headless --duration "$seconds" --belt-speed 150 \
  --crc-errors 0.01 --rss-warmup "$warmup" --recover-machine-stalls "$@" | tee "$log"
rc=${PIPESTATUS[0]}

json=$(grep '^{.*"benchmark":"cell-run"' "$log" | tail -n 1)
if [ -z "$json" ]; then
  echo "run-soak: FAIL: no JSON summary (deltapick exit code $rc)" >&2
  exit 1
fi
SOAK_JSON=$json SOAK_RC=$rc python3 - <<'PY'
import json, os, sys
s = json.loads(os.environ["SOAK_JSON"])
rc = int(os.environ["SOAK_RC"])
problems = []
if rc != 0:
    problems.append(f"deltapick exited with {rc} (end state {s.get('end_state')}: {s.get('end_reason', '')})")
if s.get("error"):
    problems.append(f"error: {s['error']}")
if s.get("unsafe_events", 1) > 0:
    problems.append(f"unsafe_events = {s.get('unsafe_events')} (double picks {s.get('double_picks')}, "
                    f"picks at no part {s.get('picks_at_no_part')}, drive commands while faulted "
                    f"{s.get('drive_commands_while_faulted')})")
for f in s.get("faults", []):
    if not f.get("recovered"):
        problems.append(f"fault {f.get('name')} at {f.get('at_s')} s did not recover ({f.get('cause')})")
stall_faults = s.get("machine_stall_faults", [])
for f in stall_faults:
    if not f.get("recovered"):
        problems.append(f"fault after a machine stall at {f.get('at_s', 0):.1f} s did not recover ({f.get('cause')})")
if s.get("end_state") in ("fault", "e-stop"):
    problems.append(f"ended in {s.get('end_state')}: {s.get('end_reason')}")
start, end = s.get("rss_start_kb", 0), s.get("rss_end_kb", 0)
growth = (end - start) / start if start > 0 else float("nan")
if s.get("rss_samples", 0) >= 2 and growth > 0.10:
    problems.append(f"resident memory grew {100 * growth:.1f} % after the warm-up ({start} -> {end} kB)")
print(f"soak: {s.get('wall_s', 0):.0f} s, picked {s.get('picked')}, missed {s.get('missed')}, "
      f"CRC errors {s.get('crc_errors')} (rig damaged {s.get('rig_corrupted_replies')} of {s.get('rig_requests')} replies), "
      f"RSS {start} -> {end} kB (max {s.get('rss_max_kb')}, growth {100 * growth:.1f} %), "
      f"unsafe events {s.get('unsafe_events')}, machine stalls {s.get('machine_stalls')} "
      f"(faults after them {len(stall_faults)}, recovered {sum(1 for f in stall_faults if f.get('recovered'))})")
if problems:
    for p in problems:
        print(f"soak: FAIL: {p}")
    sys.exit(1)
print("soak: PASS")
PY
