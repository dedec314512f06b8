#!/usr/bin/env bash
# An experiment on curio-server against `curio sweep` for the same spec, with
# the same thread count, in the same run (README "Performance"). The target:
# the server's experiment takes at most 1.2x the sweep's time.
#
#   bench/experiment_vs_sweep.sh [--build DIR] [--restarts 10] [--lengths 20,40,80,160,320]
#                                [--planners a,b,...] [--budget N] [--threads 2] [--size 1024] [--repeat 1] [--poll 0.5]
#
# The map: a size x size texture mosaic (gimp-data photographs, scripts/fetch-data.sh)
# at 16 px cells. Both sides compute Z_b (cached neither time: fresh cache folders)
# and run every job; the sweep's time is its own `seconds` (runs.json), which also
# counts extracting the map's words; the experiment's is from its POST until
# GET /api/experiments/{id} says finished (the server extracted the words at upload,
# so that is not counted), polled every --poll seconds with curl and grep. Each repeat runs the sweep first,
# then the experiment, or the other way round (alternating). Prints both times, their CPU
# seconds (the sweep's command; the server process's while it ran) and their ratios per
# repeat, and the median ratios. On a shared machine the CPU ratio says whether the server
# does more work; the wall-clock ratio is the target's.
set -euo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
build="$src/build" poll=0.5 restarts=10 lengths=20,40,80,160,320 budget="" threads=2 size=1024 repeat=1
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
    --poll) poll="$2"; shift 2 ;;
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
tick=$(getconf CLK_TCK)
server_cpu() { awk -v t="$tick" '{print ($14 + $15) / t}' "/proc/$pid/stat"; }
run_sweep() {  # sets sweep_s (its own `seconds`) and sweep_cpu (user + sys of the command)
  local r="$1"
  sweep_cpu=$( (CURIO_CACHE_DIR="$out/cache-$r" "$curio" sweep --map "$out/m/mosaic.png" --labels "$out/m/labels.png" \
    --planners "$planners" --lengths "$lengths" --restarts "$restarts" --seed 1 "${budget_flag[@]}" \
    --threads "$threads" --out "$out/sweep-$r" >/dev/null 2>&1; times) | tail -1 |
    sed 's/[ms]/ /g' | awk '{print $1 * 60 + $2 + $3 * 60 + $4}')
  sweep_s=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["seconds"])' "$out/sweep-$r/runs.json")
}
run_experiment() {  # sets exp_s (POST to finished) and exp_cpu (the server's CPU meanwhile)
  local r="$1"
  rm -rf "$out/data/cache"/* 2>/dev/null || true  # a fresh Z_b, as the sweep's fresh cache folder gives it
  local c0 t0 t1 c1 state
  c0=$(server_cpu)
  t0=$(date +%s.%N)
  id=$(curl -sf -X POST -H 'Content-Type: application/json' -d "$body" "$url/api/experiments" |
    python3 -c 'import json,sys; print(json.load(sys.stdin)["id"])')
  # Polled cheaply (curl and grep, no interpreter), so the poll takes no CPU worth counting from the server.
  while curl -sf "$url/api/experiments/$id" | grep -Eq '"state":"(queued|running)"'; do sleep "$poll"; done
  t1=$(date +%s.%N)
  c1=$(server_cpu)
  state=$(curl -sf "$url/api/experiments/$id" | grep -Eo '"state":"[a-z]+"' | cut -d'"' -f4)
  [ "$state" = finished ] || { echo "experiment $id ended $state"; exit 1; }
  curl -sf "$url/api/experiments/$id/results/runs.csv" >"$out/server-$r.csv"
  exp_s=$(python3 -c "print($t1 - $t0)")
  exp_cpu=$(python3 -c "print($c1 - $c0)")
}
ratios=() cpu_ratios=()
for r in $(seq "$repeat"); do
  # Alternating which goes first, so a drift in the machine's load does not favour one side.
  if [ $((r % 2)) -eq 1 ]; then run_sweep "$r"; run_experiment "$r"; first=sweep; else run_experiment "$r"; run_sweep "$r"; first=server; fi
  cmp -s "$out/sweep-$r/runs.csv" "$out/server-$r.csv" && same=yes || same=NO
  ratio=$(python3 -c "print(f'{$exp_s / $sweep_s:.3f}')")
  cpu_ratio=$(python3 -c "print(f'{$exp_cpu / $sweep_cpu:.3f}')")
  ratios+=("$ratio")
  cpu_ratios+=("$cpu_ratio")
  printf 'repeat %d (%s first): curio sweep %.1f s (%.1f s CPU), server experiment %.1f s (%.1f s CPU): ratio %s, CPU ratio %s; runs.csv identical: %s\n' \
    "$r" "$first" "$sweep_s" "$sweep_cpu" "$exp_s" "$exp_cpu" "$ratio" "$cpu_ratio" "$same"
  curl -sf -X DELETE "$url/api/experiments/$id" >/dev/null
done
python3 -c 'import statistics,sys; print(f"median CPU ratio {statistics.median(map(float, sys.argv[1:])):.3f}")' "${cpu_ratios[@]}"
python3 -c 'import statistics,sys; print(f"median ratio {statistics.median(map(float, sys.argv[1:])):.3f} (target <= 1.2)")' "${ratios[@]}"
