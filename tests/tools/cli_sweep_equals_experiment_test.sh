#!/usr/bin/env bash
# One experiment, two front ends: `curio sweep` and a curio-server experiment
# of the same spec write the same runs.csv, byte for byte (the server's stored
# file and its live table alike).
set -euo pipefail
curio="$1"
server="$2"
src="$3"
out="$(mktemp -d)"
pid=""
cleanup() { [ -n "$pid" ] && kill "$pid" 2>/dev/null; rm -rf "$out"; }
trap cleanup EXIT
t="$src/var/data/textures"
[ -f "$t/Plant_leaves.pat" ] || { echo "missing $t: run scripts/fetch-data.sh"; exit 1; }
export CURIO_CACHE_DIR="$out/cache"

"$curio" mosaic --textures "$t/Plant_leaves.pat" "$t/Water_ice.pat" "$t/Stone_granite1.pat" \
  --cols 16 --rows 16 --cell-px 16 --world-alpha 0.01 --seed 2 --out "$out/m" >/dev/null
"$curio" sweep --map "$out/m/mosaic.png" --labels "$out/m/labels.png" \
  --planners random-walk,word-surprise:momentum=0,topic-perplexity --lengths 3,8 --restarts 2 \
  -K 4 --budget 5000 --seed 5 --threads 2 --out "$out/cli" >/dev/null 2>&1

"$server" --port 0 --data "$out/data" --static "$src/web" --vocab "$src/data/vocab" >"$out/server.log" 2>&1 &
pid=$!
for _ in $(seq 200); do grep -q "listening on" "$out/server.log" && break; sleep 0.05; done
url=$(grep -o 'http://127.0.0.1:[0-9]*' "$out/server.log" | head -1)
[ -n "$url" ] || { echo "the server did not start"; cat "$out/server.log"; exit 1; }
curl -sf -X POST --data-binary @"$out/m/mosaic.png" "$url/api/maps?name=mosaic.png" >/dev/null
curl -sf -X PUT --data-binary @"$out/m/labels.png" "$url/api/maps/1/labels" >/dev/null
for _ in $(seq 400); do curl -sf "$url/api/maps/1" | grep -q '"status":"ready"' && break; sleep 0.05; done
curl -sf -X POST -H 'Content-Type: application/json' \
  -d '{"map_ids":[1],"planners":["random-walk","word-surprise:momentum=0","topic-perplexity"],"lengths":[3,8],
       "restarts":2,"K":4,"budget":5000,"seed":5}' \
  "$url/api/experiments" >/dev/null
state=""
for _ in $(seq 1200); do
  state=$(curl -sf "$url/api/experiments/1" | python3 -c 'import json,sys; print(json.load(sys.stdin)["state"])')
  [ "$state" = queued ] || [ "$state" = running ] || break
  sleep 0.05
done
[ "$state" = finished ] || { echo "the experiment ended $state"; curl -s "$url/api/experiments/1"; exit 1; }
curl -sf "$url/api/experiments/1/results/runs.csv" >"$out/server-runs.csv"
curl -sf "$url/api/experiments/1/runs?format=csv" >"$out/server-live.csv"

cmp "$out/cli/runs.csv" "$out/server-runs.csv" || { diff "$out/cli/runs.csv" "$out/server-runs.csv" | head; exit 1; }
cmp "$out/cli/runs.csv" "$out/server-live.csv"
[ "$(wc -l <"$out/cli/runs.csv")" -eq 13 ] || { echo "expected 12 rows"; exit 1; }
echo "curio sweep and a server experiment wrote the same runs.csv"
