#!/usr/bin/env bash
# Faults, scripted (issue #10): kill -9 during an upload, an extraction,
# stepping and results, then restart; a full disk; a read-only data folder; a
# busy port. Each starts build/server/curio-server on a free loopback port with
# its own data folder, and prints PASS/FAIL per check with what it compared.
# Exits 1 on any FAIL. Mounts (full disk, read-only) need root.
#   scripts/faults/run.sh [--build DIR] [FAULT...]   (default: all, in order)
# FAULTS: kill-upload kill-extraction kill-steps kill-results full-disk read-only busy-port
# CURIO_FAULTS_KEEP=1 keeps the work folder (its path is printed) for a look.
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
CURIO_SOURCE="$(cd "$here/../.." && pwd)"
build="$CURIO_SOURCE/build"
if [ "${1:-}" = "--build" ]; then build="$2"; shift 2; fi
CURIO_SERVER="$build/server/curio-server"
CURIO_CLI="$build/tools/curio/curio"
all=(kill-upload kill-extraction kill-steps kill-results full-disk read-only busy-port)
faults=("$@")
[ ${#faults[@]} -eq 0 ] && faults=("${all[@]}")

source "$here/lib.sh"
for f in "$here"/fault_*.sh; do source "$f"; done
for tool in curl jq sha256sum; do command -v "$tool" >/dev/null || die "$tool is needed (scripts/install-deps.sh --test)"; done
[ -x "$CURIO_SERVER" ] && [ -x "$CURIO_CLI" ] || die "build first: $CURIO_SERVER and $CURIO_CLI are missing"

FAULTS_WORK="$(mktemp -d /tmp/curio-faults.XXXXXX)"
FAULTS_STARTS=0
trap faults_cleanup EXIT
[ -n "${CURIO_FAULTS_KEEP:-}" ] && echo "work folder: $FAULTS_WORK"

started=$SECONDS
for f in "${faults[@]}"; do
  fn="fault_${f//-/_}"
  declare -F "$fn" >/dev/null || die "unknown fault '$f' (known: ${all[*]})"
  echo "== $f"
  t0=$SECONDS
  "$fn"
  echo "   ($f: $((SECONDS - t0)) s)"
done
echo "took $((SECONDS - started)) s"
echo "faults: $FAULTS_PASSED passed, $FAULTS_FAILED failed"
[ "$FAULTS_FAILED" -eq 0 ]
