#!/usr/bin/env bash
# Runs every libFuzzer target of a fuzz build (tests/fuzz, -DDELTAPICK_FUZZ=ON) for a given time each and
# prints a table: target | execs | corpus | result. Fails (exit 1) when a target crashes, trips a sanitizer
# or breaks one of its invariants; the input that did it is kept in <build-dir>/fuzz-artifacts/<target>/.
#   packaging/fuzz/run-fuzz.sh <build-dir> <seconds-per-target>
# The corpus each target grows is kept in <build-dir>/fuzz-corpus/<target>/ (the committed seeds in
# tests/fuzz/corpus/<target>/ are read, never written). docs/reliability.md "## Fuzzing".
set -uo pipefail

if [ $# -ne 2 ]; then
  echo "usage: $0 <build-dir> <seconds-per-target>" >&2
  exit 2
fi
build=$(cd "$1" && pwd) || exit 2
seconds=$2
list=$build/fuzz-targets.txt
if [ ! -s "$list" ]; then
  echo "run-fuzz: $list missing or empty: configure $build with clang and -DDELTAPICK_FUZZ=ON" >&2
  exit 2
fi

failed=0
rows=()
while read -r name max_len seeds; do
  [ -n "$name" ] || continue
  bin=$build/tests/fuzz/$name
  if [ ! -x "$bin" ]; then
    rows+=("$name|-|-|NOT BUILT")
    failed=1
    continue
  fi
  work=$build/fuzz-corpus/$name
  artifacts=$build/fuzz-artifacts/$name
  log=$build/fuzz-logs/$name.log
  mkdir -p "$work" "$artifacts" "$(dirname "$log")"
  dirs=("$work")
  [ -d "$seeds" ] && dirs+=("$seeds")
  echo "run-fuzz: $name for $seconds s (log $log)"
  "$bin" -max_total_time="$seconds" -max_len="$max_len" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$artifacts/" "${dirs[@]}" >"$log" 2>&1
  rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  corpus=$(grep -o 'corp: [0-9]*' "$log" | tail -n 1 | cut -d' ' -f2)
  if [ $rc -eq 0 ]; then
    result=ok
  else
    failed=1
    artifact=$(ls -t "$artifacts" 2>/dev/null | head -n 1)
    result="FAIL (exit $rc${artifact:+, input $artifacts/$artifact})"
    grep -m 3 -E 'ERROR: |SUMMARY: |runtime error' "$log" | sed 's/^/    /'
  fi
  rows+=("$name|${execs:--}|${corpus:--}|$result")
done <"$list"

printf '\n%-24s | %12s | %7s | %s\n' target execs corpus result
printf '%s\n' "-------------------------+--------------+---------+--------"
for row in "${rows[@]}"; do
  IFS='|' read -r n e c r <<<"$row"
  printf '%-24s | %12s | %7s | %s\n' "$n" "$e" "$c" "$r"
done
exit $failed
