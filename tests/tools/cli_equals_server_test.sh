#!/usr/bin/env bash
# One run, two front ends: the same budget-mode run through `curio explore` and
# through a curio-server session gives the same summary.json, but for where it
# came from (`source`), the timings and the times.
set -euo pipefail
curio="$1"
server="$2"
src="$3"
. "$src/tests/lib/start_server.sh"

make_mosaic "$out/m"
run=(--steps 12 --budget 5000 -K 4 --seed 5 --planner stochastic-coverage)
"$curio" explore --map "$out/m/mosaic.png" --labels "$out/m/labels.png" "${run[@]}" --out "$out/cli" >/dev/null 2>&1

start_server
upload_mosaic "$out/m"
curl -sf -X POST -H 'Content-Type: application/json' \
  -d '{"map_id":1,"steps":12,"budget":5000,"K":4,"seed":5,"planner":"stochastic-coverage","period_ms":1}' \
  "$url/api/sessions" >/dev/null
for _ in $(seq 600); do curl -sf "$url/api/sessions/1" | grep -q '"results_ready":true' && break; sleep 0.05; done
curl -sf "$url/api/sessions/1/results/summary.json" >"$out/server.json"

# The server session's period was 1 ms (only the period differs: it does not change a budget-mode run).
python3 - "$out/cli/summary.json" "$out/server.json" <<'PY'
import json, sys
cli, srv = (json.load(open(p)) for p in sys.argv[1:3])
for d in (cli, srv):
    for k in ("source", "timings_s", "started_at", "finished_at"):
        d.pop(k)
    d["parameters"].pop("period_ms")
if cli != srv:
    for k in sorted(set(cli) | set(srv)):
        if cli.get(k) != srv.get(k):
            print(f"{k}:\n  cli    {json.dumps(cli.get(k))[:300]}\n  server {json.dumps(srv.get(k))[:300]}")
    sys.exit("the CLI's and the server's summaries differ")
PY
echo "curio explore and a server session wrote the same summary.json"
