#!/usr/bin/env bash
# An experiment on curio-server against `curio sweep` for the same spec, with
# the same thread count, in the same run (README "Performance"). The target:
# the server's experiment takes at most 1.2x the sweep's time.
#
#   bench/experiment_vs_sweep.sh [--build DIR] [--restarts 10] [--lengths 20,40,80,160,320]
#                                [--planners a,b,...] [--budget N] [--threads 2] [--size 1024] [--repeat 1]
#
# The map: a size x size texture mosaic (gimp-data photographs, scripts/fetch-data.sh)
# at 16 px cells. Both sides compute Z_b (cached neither time: fresh cache folders)
# and run every job; the sweep's time is its own `seconds` (runs.json), which also
# counts extracting the map's words; the experiment's is from its POST until
# GET /api/experiments/{id} says finished (the server extracted the words at upload,
# so that is not counted), polled every 0.1 s. Each repeat runs the sweep first,
# then the experiment. Prints both times and their ratio per repeat, and the median ratio.
set -euo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
build="$src/build" restarts=10 lengths=20,40,80,160,320 budget="" threads=2 size=1024 repeat=1
planners=random-walk,stochastic-coverage,word-perplexity,topic-perplexity
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build="$2"; shift 2 ;;
    --restarts) restarts="$2"; shift 2 ;;
    --lengths) lengths="$2"; shift 2 ;;
    --planners) planners="$2"; shift 2 ;;
    --budget) budget="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --size) size="$2"; shift 2 ;;
    --repeat) repeat="$2"; shift 2 ;;
    *) echo "unknown option $1 (see the header of $0)"; exit 2 ;;
  esac
done
curio="$build/tools/curio/curio" server="$build/server/curio-server"
out="$(mktemp -d)"
pid=""
cleanup() { [ -n "$pid" ] && kill "$pid" 2>/dev/null; rm -rf "$out"; }
trap cleanup EXIT
t="$src/var/data/textures"
[ -f "$t/Plant_leaves.pat" ] || { echo "missing $t: run scripts/fetch-data.sh"; exit 1; }
cells=$((size / 16))
"$curio" mosaic --textures "$t/Plant_leaves.pat" "$t/Water_ice.pat" "$t/Stone_granite1.pat" "$t/Wood_walnut.pat" \
  --cols "$cells" --rows "$cells" --cell-px 16 --world-alpha 0.01 --seed 4 --out "$out/m" >/dev/null

"$server" --port 0 --data "$out/data" --static "$src/web" --vocab "$src/data/vocab" --workers "$threads" \
  --max-experiment-jobs 100000 >"$out/server.log" 2>&1 &
pid=$!
for _ in $(seq 200); do grep -q "listening on" "$out/server.log" && break; sleep 0.05; done
url=$(grep -o 'http://127.0.0.1:[0-9]*' "$out/server.log" | head -1)
[ -n "$url" ] || { echo "the server did not start"; cat "$out/server.log"; exit 1; }
curl -sf -X POST --data-binary @"$out/m/mosaic.png" "$url/api/maps?name=mosaic.png" >/dev/null
curl -sf -X PUT --data-binary @"$out/m/labels.png" "$url/api/maps/1/labels" >/dev/null
for _ in $(seq 1200); do curl -sf "$url/api/maps/1" | grep -q '"status":"ready"' && break; sleep 0.1; done

budget_flag=() budget_json=""
[ -n "$budget" ] && budget_flag=(--budget "$budget") && budget_json=",\"budget\":$budget"
json_list() { python3 -c 'import json,sys; print(json.dumps(sys.argv[1].split(",")))' "$1"; }
body="{\"map_ids\":[1],\"planners\":$(json_list "$planners"),\"lengths\":[$lengths],\"restarts\":$restarts,\"seed\":1$budget_json}"
ratios=()
for r in $(seq "$repeat"); do
  CURIO_CACHE_DIR="$out/cache-$r" "$curio" sweep --map "$out/m/mosaic.png" --labels "$out/m/labels.png" \
    --planners "$planners" --lengths "$lengths" --restarts "$restarts" --seed 1 "${budget_flag[@]}" \
    --threads "$threads" --out "$out/sweep-$r" >/dev/null 2>&1
  sweep_s=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["seconds"])' "$out/sweep-$r/runs.json")
  # A fresh Z_b for the server too: its cache is keyed by the words and parameters, so move the last one away.
  rm -rf "$out/data/cache"/* 2>/dev/null || true
  t0=$(date +%s.%N)
  id=$(curl -sf -X POST -H 'Content-Type: application/json' -d "$body" "$url/api/experiments" |
    python3 -c 'import json,sys; print(json.load(sys.stdin)["id"])')
  while :; do
    state=$(curl -sf "$url/api/experiments/$id" | python3 -c 'import json,sys; print(json.load(sys.stdin)["state"])')
    [ "$state" = queued ] || [ "$state" = running ] || break
    sleep 0.1
  done
  t1=$(date +%s.%N)
  [ "$state" = finished ] || { echo "experiment $id ended $state"; exit 1; }
  curl -sf "$url/api/experiments/$id/results/runs.csv" >"$out/server-$r.csv"
  cmp -s "$out/sweep-$r/runs.csv" "$out/server-$r.csv" && same=yes || same=NO
  exp_s=$(python3 -c "print($t1 - $t0)")
  ratio=$(python3 -c "print(f'{$exp_s / $sweep_s:.3f}')")
  ratios+=("$ratio")
  printf 'repeat %d: curio sweep %.1f s, server experiment %.1f s, ratio %s (runs.csv identical: %s)\n' \
    "$r" "$sweep_s" "$exp_s" "$ratio" "$same"
  curl -sf -X DELETE "$url/api/experiments/$id" >/dev/null
done
python3 -c 'import statistics,sys; print(f"median ratio {statistics.median(map(float, sys.argv[1:])):.3f} (target <= 1.2)")' "${ratios[@]}"
