# Sourced by the shell tests that need a live curio-server, once they have set
# $curio, $server and $src (the source tree): a temporary folder $out, removed
# on exit with the server stopped; a small labelled mosaic; a server on a free
# loopback port with its data in $out; that mosaic uploaded as map 1.

out="$(mktemp -d)"
pid=""
cleanup() { [ -n "$pid" ] && kill "$pid" 2>/dev/null; rm -rf "$out"; }
trap cleanup EXIT
export CURIO_CACHE_DIR="$out/cache"  # Z_b's cache: this test's own

# make_mosaic DIR: a 16x16-cell mosaic of three textures and its exact labels (mosaic.png, labels.png).
make_mosaic() {
  local t="$src/var/data/textures"
  [ -f "$t/Plant_leaves.pat" ] || { echo "missing $t: run scripts/fetch-data.sh"; exit 1; }
  "$curio" mosaic --textures "$t/Plant_leaves.pat" "$t/Water_ice.pat" "$t/Stone_granite1.pat" \
    --cols 16 --rows 16 --cell-px 16 --world-alpha 0.01 --seed 2 --out "$1" >/dev/null
}

# start_server [FLAGS...]: curio-server on a free port, data in $out/data, log in $out/server.log;
# sets $pid and $url (http://127.0.0.1:PORT).
start_server() {
  "$server" --port 0 --data "$out/data" --static "$src/web" --vocab "$src/data/vocab" "$@" >"$out/server.log" 2>&1 &
  pid=$!
  for _ in $(seq 200); do grep -q "listening on" "$out/server.log" && break; sleep 0.05; done
  url=$(grep -o 'http://127.0.0.1:[0-9]*' "$out/server.log" | head -1)
  [ -n "$url" ] || { echo "the server did not start"; cat "$out/server.log"; exit 1; }
}

# upload_mosaic DIR: DIR's mosaic.png and labels.png as map 1, its words extracted (curl, no token).
upload_mosaic() {
  curl -sf -X POST --data-binary @"$1/mosaic.png" "$url/api/maps?name=mosaic.png" >/dev/null
  curl -sf -X PUT --data-binary @"$1/labels.png" "$url/api/maps/1/labels" >/dev/null
  for _ in $(seq 400); do curl -sf "$url/api/maps/1" | grep -q '"status":"ready"' && break; sleep 0.05; done
}
