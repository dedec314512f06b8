#!/usr/bin/env bash
# One experiment, two front ends: `curio sweep` and a curio-server experiment
# of the same spec write the same runs.csv, byte for byte (the server's stored
# file and its live table alike).
set -euo pipefail
curio="$1"
server="$2"
src="$3"
. "$src/tests/lib/start_server.sh"

make_mosaic "$out/m"
"$curio" sweep --map "$out/m/mosaic.png" --labels "$out/m/labels.png" \
  --planners random-walk,word-surprise:momentum=0,topic-perplexity --lengths 3,8 --restarts 2 \
  -K 4 --budget 5000 --seed 5 --threads 2 --out "$out/cli" >/dev/null 2>&1

start_server
upload_mosaic "$out/m"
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
