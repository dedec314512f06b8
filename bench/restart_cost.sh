#!/usr/bin/env bash
# What a restart costs with ended sessions in the store (README "Performance",
# "Restarting with stored sessions"): curio-server runs N budget-mode sessions
# of S steps to their results on a 16x16-cell texture mosaic, then is stopped
# and started again R times, alternately
#   kept:     as it is (each ended session comes back from its view.curio), and
#   replayed: with every sessions/<id>/view.curio removed first, so each is
#             replayed step by step from its seed (what every restart did
#             before views were kept; it keeps the views again),
# each timed from the start of the process until /api/health says
# sessions_restored (the map's words are extracted again first, in both).
# Prints each restart, the medians, their ratio and the steps each replayed
# (curio_session_replayed_steps_total).
#
#   bench/restart_cost.sh [--build DIR] [--sessions 6] [--steps 300] [--repeat 3]
set -euo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
build="$src/build" sessions=6 steps=300 repeat=3
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build="$2"; shift 2 ;;
    --sessions) sessions="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    --repeat) repeat="$2"; shift 2 ;;
    *) echo "usage: bench/restart_cost.sh [--build DIR] [--sessions N] [--steps S] [--repeat R]" >&2; exit 2 ;;
  esac
done
curio="$build/tools/curio/curio"
server="$build/server/curio-server"
for f in "$curio" "$server"; do [ -x "$f" ] || { echo "missing $f: build first (scripts/build.sh)" >&2; exit 1; }; done
. "$src/tests/lib/start_server.sh"

now() { date +%s.%N; }
elapsed() { python3 -c "import sys; print(f'{float(sys.argv[2]) - float(sys.argv[1]):.2f}')" "$1" "$2"; }
stop_server() { kill "$pid"; wait "$pid" 2>/dev/null || true; pid=""; }
restored() { curl -sf "$url/api/health" 2>/dev/null | grep -q '"sessions_restored":true'; }
replayed() { curl -sf "$url/api/metrics" | awk '/^curio_session_replayed_steps_total/ {print $2}'; }
# Sets $took. The server's port changes at each start: start_server waits for its log to name it.
restart() {
  local t0
  t0=$(now)
  start_server
  until restored; do sleep 0.05; done
  took=$(elapsed "$t0" "$(now)")
}

make_mosaic "$out/m"
start_server
upload_mosaic "$out/m"
t0=$(now)
for i in $(seq "$sessions"); do
  curl -sf -X POST -H 'Content-Type: application/json' \
    -d "{\"map_id\":1,\"steps\":$steps,\"period_ms\":0,\"seed\":$i}" "$url/api/sessions" >/dev/null
done
ready() { curl -sf "$url/api/sessions?limit=100" | grep -o '"results_ready":true' | wc -l; }
until [ "$(ready)" -eq "$sessions" ]; do sleep 0.2; done
echo "$sessions sessions x $steps steps run to their results in $(elapsed "$t0" "$(now)") s"
stop_server

kept=() replay=()
for r in $(seq "$repeat"); do
  rm -f "$out"/data/sessions/*/view.curio
  restart
  replay+=("$took")
  echo "restart $r, replayed: $took s ($(replayed) steps replayed)"
  stop_server
  restart
  kept+=("$took")
  echo "restart $r, kept:     $took s ($(replayed) steps replayed)"
  stop_server
done
python3 - "${#kept[@]}" "${kept[@]}" "${replay[@]}" <<'PY'
import statistics, sys
n = int(sys.argv[1])
kept, replay = [float(x) for x in sys.argv[2:2 + n]], [float(x) for x in sys.argv[2 + n:]]
k, r = statistics.median(kept), statistics.median(replay)
print(f"median restart: kept {k:.2f} s, replayed {r:.2f} s; kept/replayed {k / r:.2f}")
PY
