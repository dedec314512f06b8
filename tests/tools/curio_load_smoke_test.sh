#!/usr/bin/env bash
# curio-load end to end for 10 s: it starts its own server, uploads a small
# mosaic, holds 2 sessions x 2 viewers, reports every figure and exits 0 with
# no errors; it refuses a server that is not on loopback.
set -euo pipefail
load="$1"; server="$2"; curio="$3"; src="$4"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
t="$src/var/data/textures"
[ -f "$t/Plant_leaves.pat" ] || { echo "missing $t: run scripts/fetch-data.sh"; exit 1; }
"$curio" mosaic --textures "$t/Plant_leaves.pat" "$t/Water_ice.pat" "$t/Stone_granite1.pat" \
  --cols 24 --rows 24 --cell-px 16 --world-alpha 0.01 --seed 2 --out "$out/m" >/dev/null

"$load" --server-bin "$server" --map "$out/m/mosaic.png" --labels "$out/m/labels.png" -N 2 -M 2 --duration 10 \
  --report-every 5 >"$out/log" 2>&1 || { cat "$out/log"; echo "curio-load failed"; exit 1; }
cat "$out/log"
for want in "steps: " "late steps: " "delivery latency: p50" "dropped frames: 0; errors: 0 HTTP, 0 WebSocket" \
  "server RSS:" "2 sessions x 2 viewers"; do
  grep -qF "$want" "$out/log" || { echo "missing '$want' in the report"; exit 1; }
done
# Steps were taken and their frames reached the viewers.
grep -Eq "steps: [1-9][0-9]* taken" "$out/log" || { echo "no steps taken"; exit 1; }
grep -Eq "over [1-9][0-9]* step frames" "$out/log" || { echo "no step frames received"; exit 1; }

for url in http://10.0.0.1:8080 http://example.com:8080 http://192.168.1.1:80; do
  if "$load" --server "$url" --map-id 1 --duration 1 >"$out/refused" 2>&1; then echo "accepted $url"; exit 1; fi
  grep -q "loopback" "$out/refused" || { cat "$out/refused"; exit 1; }
done
