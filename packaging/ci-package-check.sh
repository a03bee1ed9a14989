#!/usr/bin/env bash
# Builds the Debian package from a built tree, installs it with apt-get, runs the INSTALLED deltapick
# (--version, the example configuration, a short headless production on the virtual rig) and removes
# the package again. Called by .ci/run after the test suite; by hand:
#   bash packaging/ci-package-check.sh build/dev
# Runs apt-get as root, or through sudo when started as another user (like install-deps.sh).
# The production runs with the source and build trees hidden (a private mount namespace with an empty
# tmpfs over the checkout and the build tree), so it can only use what the package installed; where
# no mount namespace can be made it runs with them visible and says so.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source_dir=$(cd "$here/.." && pwd)
build_dir=$(cd "${1:?usage: ci-package-check.sh BUILD_DIR}" && pwd)
[ -f "$build_dir/CPackConfig.cmake" ] || { echo "package-check: $build_dir is not a configured build tree" >&2; exit 1; }

as_root=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "package-check: run as root or install sudo" >&2; exit 1; }
  as_root=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive

step() { printf '\n== package-check: %s (%ss)\n' "$1" "$SECONDS"; }
fail() { echo "package-check: FAILED: $*" >&2; exit 1; }

work=$(mktemp -d /tmp/deltapick-package-check.XXXXXX)
installed=0
cleanup() {
  if [ "$installed" -eq 1 ]; then
    echo "package-check: removing the package after a failure"
    "${as_root[@]}" apt-get remove -y -q deltapick >/dev/null || true
  fi
  rm -rf "$work"
}
trap cleanup EXIT

step "cpack -G DEB"
rm -f "$build_dir"/package/deltapick_*.deb
cpack -G DEB --config "$build_dir/CPackConfig.cmake" -B "$build_dir/package" >"$work/cpack.log" 2>&1 \
  || { cat "$work/cpack.log"; fail "cpack"; }
debs=("$build_dir"/package/deltapick_*.deb)
[ ${#debs[@]} -eq 1 ] && [ -f "${debs[0]}" ] || fail "expected one deltapick_*.deb in $build_dir/package"
deb=${debs[0]}
echo "$(basename "$deb"): $(du -h "$deb" | cut -f1)"
dpkg-deb --field "$deb" Package Version Architecture Depends

step "package contents"
dpkg-deb --contents "$deb" | awk '{print $NF}' | sed 's|^\./|/|' >"$work/contents"
required=(
  /usr/bin/deltapick
  /usr/bin/deltapick-rig
  /usr/share/deltapick/firmware/io-board.elf
  /usr/share/deltapick/firmware/io-board.hex
  /usr/share/applications/org.deltapick.DeltaPick.desktop
  /usr/share/icons/hicolor/scalable/apps/org.deltapick.DeltaPick.svg
  /usr/share/metainfo/org.deltapick.DeltaPick.metainfo.xml
  /usr/lib/udev/rules.d/60-deltapick-serial.rules
  /usr/share/deltapick/examples/hardware.json
  /usr/share/deltapick/examples/deltapick-realtime.conf
  /usr/share/doc/deltapick/install.md
  /usr/share/doc/deltapick/hardware-guide.md
)
for f in "${required[@]}"; do
  grep -qx "$f" "$work/contents" || fail "$f is not in the package"
done
echo "all ${#required[@]} required files present ($(grep -cv '/$' "$work/contents") files in all)"

step "apt-get install"
if dpkg-query -W -f='${Status}' deltapick 2>/dev/null | grep -q 'install ok installed'; then
  "${as_root[@]}" apt-get remove -y -q deltapick >/dev/null
fi
installed=1
"${as_root[@]}" apt-get install -y -q "$deb" >"$work/apt.log" 2>&1 \
  || { cat "$work/apt.log"; fail "apt-get install"; }
grep -E '^(Setting up|Unpacking) deltapick' "$work/apt.log" || true
[ "$(command -v deltapick)" = /usr/bin/deltapick ] || fail "deltapick is not /usr/bin/deltapick on PATH"

step "metadata"
if command -v appstreamcli >/dev/null; then
  appstreamcli validate --no-net /usr/share/metainfo/org.deltapick.DeltaPick.metainfo.xml || fail "appstreamcli validate"
else
  echo "appstreamcli not installed: AppStream validation skipped"
fi
if command -v desktop-file-validate >/dev/null; then
  desktop-file-validate /usr/share/applications/org.deltapick.DeltaPick.desktop || fail "desktop-file-validate"
else
  echo "desktop-file-validate not installed: desktop entry validation skipped"
fi

step "deltapick --version"
version=$(deltapick --version) || fail "deltapick --version exited with $?"
echo "$version"
expected=$(dpkg-query -W -f='${Version}' deltapick)
[[ "$version" == *"$expected"* ]] || fail "--version says '$version', the package is $expected"

# A private HOME and XDG directories: a first run with nothing configured or calibrated.
export HOME="$work/home" XDG_CONFIG_HOME="$work/home/.config" XDG_DATA_HOME="$work/home/.local/share"
export XDG_CACHE_HOME="$work/home/.cache" XDG_RUNTIME_DIR="$work/runtime" QT_QPA_PLATFORM=offscreen
mkdir -p "$HOME" "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
unset DELTAPICK_IO_BOARD_ELF

step "example configuration"
deltapick --page explorer --config /usr/share/deltapick/examples/hardware.json --screenshot "$work/window.png" 2>"$work/config.err" \
  || { cat "$work/config.err"; fail "deltapick --config hardware.json exited with $?"; }
! grep '^deltapick:' "$work/config.err" || fail "the example configuration was not accepted cleanly"
[ -s "$work/window.png" ] || fail "no window rendered with the example configuration"
echo "hardware.json accepted without errors or warnings"

step "headless production from the installed files"
cat >"$work/summary.py" <<'EOF'
import json, sys
lines = [l for l in open(sys.argv[1], encoding="utf-8").read().splitlines() if l.startswith("{")]
if not lines:
    sys.exit("no JSON line in the output")
s = json.loads(lines[-1])
problems = []
if s.get("benchmark") != "cell-run": problems.append(f"benchmark = {s.get('benchmark')!r}")
if "error" in s: problems.append(f"error = {s['error']!r}")
if s.get("completed") is not True: problems.append(f"completed = {s.get('completed')!r} ({s.get('end_reason')})")
if s.get("simulated") is not True: problems.append(f"simulated = {s.get('simulated')!r}")
if s.get("decided") != 3: problems.append(f"decided = {s.get('decided')!r}, expected 3")
if not isinstance(s.get("picked"), int) or s["picked"] < 1: problems.append(f"picked = {s.get('picked')!r}, expected >= 1")
if s.get("double_picks") != 0: problems.append(f"double_picks = {s.get('double_picks')!r}")
if problems:
    sys.exit("JSON summary: " + "; ".join(problems))
print(f"JSON summary ok: picked {s['picked']} of {s['decided']}, {s['picks_per_min']:.1f} picks/min, wall {s['wall_s']:.1f} s")
EOF
run=(deltapick --headless --parts 3 --belt-speed 150 --part-rate 0.5 --timeout 90)
# A private mount namespace (as root, or as a user through a user namespace) whose empty tmpfs
# mounts hide the build and source trees.
namespace=(unshare --mount)
[ "$(id -u)" -eq 0 ] || namespace+=(--map-root-user)
isolated=0
if "${namespace[@]}" sh -c 'mount -t tmpfs -o size=1m none "$1"' sh "$work" 2>/dev/null; then
  isolated=1
else
  echo "note: cannot create a mount namespace; the build tree stays visible to this run"
fi
headless() { # one run, output in run.log and run.err; returns deltapick's exit code
  if [ "$isolated" -eq 1 ]; then
    local hide='for d in "$1" "$2"; do mount -t tmpfs -o size=1m deltapick-hidden "$d" || exit 97; done; shift 2; cd /tmp && exec "$@"'
    "${namespace[@]}" sh -c "$hide" sh "$build_dir" "$source_dir" "${run[@]}" >"$work/run.log" 2>"$work/run.err"
  else
    (cd /tmp && "${run[@]}") >"$work/run.log" 2>"$work/run.err"
  fi
}
# The virtual rig runs in real time. A machine that stops running its threads for more than 25 ms (a
# loaded PC, a virtual machine's host) lets the drives run on old commands, and the cell rightly stops on
# it; the rig then says "machine stall:" (tests/run-retrying-machine-stalls.sh has the same policy). Such
# a run is inconclusive and runs again, up to 3 times; any other failure, a packaging error above all,
# fails at once.
attempts=3
for (( attempt = 1; attempt <= attempts; ++attempt )); do
  set +e
  headless
  rc=$?
  set -e
  tail -n 25 "$work/run.log"
  if [ "$rc" -eq 0 ] && python3 "$work/summary.py" "$work/run.log"; then
    break
  fi
  [ "$rc" -eq 0 ] || echo "deltapick --headless exited with $rc"
  stall=$(grep -m 1 -o 'machine stall: .*' "$work/run.err" || true)
  if [ -z "$stall" ] || [ "$attempt" -eq "$attempts" ]; then
    tail -n 40 "$work/run.err"
    fail "headless production (attempt $attempt of $attempts${stall:+, after a machine stall})"
  fi
  echo "package-check: attempt $attempt failed after a machine stall; once more. The rig said: $stall"
done
if [ "$isolated" -eq 1 ]; then
  echo "ran with $build_dir and $source_dir hidden: firmware and data came from the package"
fi

step "first run wrote a valid configuration"
[ -s "$XDG_CONFIG_HOME/deltapick/deltapick.json" ] || fail "no $XDG_CONFIG_HOME/deltapick/deltapick.json after the first run"
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["version"] == 2 and d["devices"] == "virtual", d' \
  "$XDG_CONFIG_HOME/deltapick/deltapick.json" || fail "the written configuration is not a version-2 virtual-rig file"
echo "$XDG_CONFIG_HOME/deltapick/deltapick.json written (devices: virtual)"

step "apt-get remove"
"${as_root[@]}" apt-get remove -y -q deltapick >"$work/remove.log" 2>&1 || { cat "$work/remove.log"; fail "apt-get remove"; }
installed=0
grep -E '^Removing deltapick' "$work/remove.log" || true
[ ! -e /usr/bin/deltapick ] && [ ! -e /usr/share/deltapick/firmware/io-board.elf ] \
  || fail "files left behind after apt-get remove"

echo "package-check: passed in ${SECONDS}s"
