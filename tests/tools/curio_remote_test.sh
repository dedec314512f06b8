#!/usr/bin/env bash
# `curio remote` against a live curio-server with an access token: every
# subcommand, the paper's experiment in three commands, --json output as the
# server sent it (parsed with python3), CSV tables as the server's, and each
# exit status a script tests: 2 usage, 3 unreachable, 4 refused (bad token,
# unknown id), 5 server error (busy), 6 timeout, 7 a cancelled experiment.
set -euo pipefail
curio="$1"
server="$2"
src="$3"
. "$src/tests/lib/start_server.sh"

make_mosaic "$out/m"
start_server --token s3cret --max-sessions 3 --workers 2
export CURIO_SERVER="$url" CURIO_TOKEN=s3cret
py=/usr/bin/python3  # Debian's, as CI runs it
r() { "$curio" remote "$@"; }
fail() { echo "FAIL: $*"; [ -f "$out/err" ] && cat "$out/err"; exit 1; }
# expect STATUS CMD...: runs CMD (stdout to $out/stdout, stderr to $out/err) and checks its exit status.
expect() {
  local want="$1"; shift
  local got=0
  "$@" >"$out/stdout" 2>"$out/err" || got=$?
  [ "$got" = "$want" ] || fail "exit $got, not $want: $*"
}
# field EXPR: the value of d<EXPR> of the JSON on stdin.
field() { "$py" -c 'import json, sys; d = json.load(sys.stdin); print(eval("d" + sys.argv[1]))' "$1"; }
has() { grep -qF -- "$1" "$2" || fail "'$1' not in $2: $(head -c 600 "$2")"; }
# served PATH: what the server answers at PATH, as curio remote prints it (ending in a newline).
served() { curl -sf "$url$1" | sed -e '$a\'; }

# --- help: `curio --help` shows remote; `curio remote --help` documents the exit statuses.
"$curio" --help | grep -q "remote" || fail "curio --help does not show remote"
r --help >"$out/help"
for want in "Exit status:" "  3  the server cannot be reached" "  6  timed out" "  7  the session or experiment failed" \
  "experiments table"; do
  has "$want" "$out/help"
done

# --- usage errors: 2
expect 2 r maps show
expect 2 r maps show abc
expect 2 r no-such-group
expect 2 r sessions create --steps 5
expect 2 r --server https://example.org health
has "https is not supported" "$out/err"
expect 2 r maps list --csv --json
expect 2 r experiments table 1 --format xml

# --- unreachable: 3 (a port nothing listens on)
free_port=$("$py" -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
expect 3 r --server "http://127.0.0.1:$free_port" health
has "cannot reach http://127.0.0.1:$free_port" "$out/err"

# --- health
r health | grep -q "is ok: API" || fail "health"
[ "$(r health --json | field '["status"]')" = ok ] || fail "health --json"

# --- a bad token, and none: 4, with the server's problem on one line
expect 4 env CURIO_TOKEN=wrong "$curio" remote maps upload "$out/m/mosaic.png"
has "Access token required" "$out/err"
has "(HTTP 401)" "$out/err"
[ "$(wc -l <"$out/err")" -eq 1 ] || fail "a problem is one line"
expect 4 env -u CURIO_TOKEN "$curio" remote maps upload "$out/m/mosaic.png"
# --token-file: the token from a file (a change with it reaches the route: 404, not 401)
echo s3cret >"$out/token"
expect 4 env -u CURIO_TOKEN "$curio" remote --token-file "$out/token" sessions delete 99
has "(HTTP 404)" "$out/err"

# --- maps: upload (with labels, waiting), list, show
id=$(r maps upload "$out/m/mosaic.png" --labels "$out/m/labels.png" --wait 2>"$out/err")
[ "$id" = 1 ] || fail "upload printed '$id'"
has "ready" "$out/err"
r maps list | grep -q "mosaic.png" || fail "maps list"
[ "$(r maps list --json | field '["maps"][0]["status"]')" = ready ] || fail "maps list --json"
r maps list --format csv | head -1 | grep -q "^id,name,size" || fail "maps list --format csv"
r maps show 1 | grep -q "with labels" || fail "maps show"
# --json is the server's JSON as it sent it, byte for byte.
cmp <(r maps show 1 --json) <(served /api/maps/1) || fail "maps show --json differs from the server's"
expect 4 r maps show 99
has "(HTTP 404)" "$out/err"

# --- sessions: create (not started), start, pause, wait and watch time out, resume, watch to the end
run=(--steps 30 --budget 5000 -K 4 --seed 5 --planner stochastic-coverage)
s1=$(r sessions create --map 1 "${run[@]}" --period-ms 100 --no-start 2>/dev/null)
[ "$(r sessions show "$s1" --json | field '["state"]')" = created ] || fail "--no-start"
r sessions start "$s1" | grep -q "running" || fail "sessions start"
[ "$(r sessions pause "$s1" --json | field '["state"]')" = paused ] || fail "sessions pause"
expect 6 r sessions wait "$s1" --timeout 0.5
has "--timeout 0.5 s passed while waiting for session $s1" "$out/err"
expect 6 r sessions watch "$s1" --timeout 0.5
has "is paused" "$out/err"
r sessions resume "$s1" >/dev/null
r sessions watch "$s1" --quiet | grep -q "results ready" || fail "sessions watch"
r sessions results "$s1" | grep -q "vs the truth:" || fail "sessions results"
[ "$(r sessions results "$s1" --json | field '["steps"]')" = 30 ] || fail "results --json"
cmp <(r sessions results "$s1" --json) <(served "/api/sessions/$s1/results/summary.json") || fail "results as sent"
r sessions results "$s1" --out "$out/results" 2>/dev/null
for f in summary.json path.csv labelling.png path.png model.curio truth.png; do
  [ -s "$out/results/$f" ] || fail "results --out lacks $f"
done
r sessions results "$s1" --zip "$out/results.zip" 2>/dev/null
"$py" -c 'import sys, zipfile; n = zipfile.ZipFile(sys.argv[1]).namelist(); assert "session-'"$s1"'/summary.json" in n, n' \
  "$out/results.zip" || fail "results --zip"

# watch --json: the stream's frames, one JSON object per line, from hello to goodbye.
s2=$(r sessions create --map 1 "${run[@]}" --period-ms 0 2>/dev/null)
r sessions watch "$s2" --json --quiet >"$out/frames"
"$py" - "$out/frames" <<'PY' || fail "watch --json frames"
import json, sys
frames = [json.loads(line) for line in open(sys.argv[1])]
types = [f["type"] for f in frames]
assert types[0] == "hello", types
assert "results" in types and types[-1] == "goodbye", types
results = next(f for f in frames if f["type"] == "results")
assert results["data"]["steps"] == 30, results["data"]["steps"]
PY

# step and stop: one step, then the results of that path.
s3=$(r sessions create --map 1 "${run[@]}" --no-start 2>/dev/null)
r sessions step "$s3" >/dev/null
r sessions stop "$s3" | grep -q "finished" || fail "sessions stop"
[ "$(r sessions wait "$s3" --json | field '["results_ready"]')" = True ] || fail "wait after stop"

# list: filters, pages, formats
[ "$(r sessions list --json | "$py" -c 'import json, sys; print(len(json.load(sys.stdin)["sessions"]))')" = 3 ] ||
  fail "sessions list"
[ "$(r sessions list --limit 1 --all --json | "$py" -c 'import json, sys; print(len(json.load(sys.stdin)["sessions"]))')" = 3 ] ||
  fail "sessions list --all"
r sessions list --map 1 --state finished --format csv | head -1 | grep -q "^id,map,state" || fail "sessions list csv"
expect 4 r sessions list --state sleeping
has "field state" "$out/err"

# the server busy: --max-sessions 3 sessions not yet ended, a fourth is a 503 (exit 5) with Retry-After
busy=()
for _ in 1 2 3; do busy+=("$(r sessions create --map 1 "${run[@]}" --no-start 2>/dev/null)"); done
expect 5 r sessions create --map 1 "${run[@]}" --no-start
has "retry after" "$out/err"
for s in "${busy[@]}"; do r sessions delete "$s" | grep -q "deleted session $s" || fail "sessions delete"; done
expect 4 r sessions show "${busy[0]}"
expect 4 r sessions watch 99
has "Unknown session" "$out/err"
expect 4 r sessions create --map 1 --steps 0
has "field steps" "$out/err"

# --- experiments: the paper's experiment in three commands (a small one)
exp=$(r experiments run --map "$id" --planners random-walk,topic-perplexity --lengths 3,8 --restarts 2 -K 4 \
  --budget 5000 --seed 5 --wait 2>/dev/null)
r experiments table "$exp" >"$out/table"
has "topic-perplexity" "$out/table"
has "±" "$out/table"
has "mi_truth_words" "$out/table"
cmp <(r experiments table "$exp" --csv) <(served "/api/experiments/$exp/aggregate?format=csv") ||
  fail "table --csv is not the server's CSV"
cmp <(r experiments table "$exp" --runs --format csv) <(served "/api/experiments/$exp/results/runs.csv") ||
  fail "table --runs --csv is not runs.csv"
[ "$(r experiments table "$exp" --json | field '["rows"][0]["length"]')" = 3 ] || fail "table --json"
r experiments table "$exp" --metrics all | head -1 | grep -q "nmi_batch_cells" || fail "--metrics all"
r experiments table "$exp" --runs | head -1 | grep -q "mi_truth_words" || fail "table --runs"
expect 2 r experiments table "$exp" --metrics mi_of_nothing
r experiments show "$exp" | grep -q "planners: random-walk, topic-perplexity" || fail "experiments show"
r experiments watch "$exp" --quiet | grep -q "finished" || fail "experiments watch of a finished one"
r experiments results "$exp" --out "$out/exp" 2>/dev/null
for f in runs.csv runs.json aggregate.csv mi_vs_truth.png mi_vs_batch.svg; do
  [ -s "$out/exp/$f" ] || fail "experiments results lacks $f"
done
expect 4 r experiments table 99

# watch a running one, its frames as JSON
exp2=$(r experiments run --map 1 --planners random-walk --lengths 4 --restarts 3 -K 4 --budget 5000 2>/dev/null)
r experiments watch "$exp2" --json --quiet >"$out/exp-frames"
"$py" - "$out/exp-frames" <<'PY' || fail "experiments watch --json"
import json, sys
frames = [json.loads(line) for line in open(sys.argv[1])]
assert frames[0]["type"] == "hello", frames[0]["type"]
last = frames[-1]["data"]["experiment"]
assert last["state"] == "finished" and last["results_ready"], last["state"]
assert last["progress"]["jobs_done"] == 3, last["progress"]
PY

# a long one: waiting times out (6), cancelled it is a failed run (7), then deleted
exp3=$(r experiments run --map 1 --lengths 2000 --restarts 50 -K 4 2>/dev/null)
expect 6 r experiments wait "$exp3" --timeout 0.5
r experiments cancel "$exp3" >/dev/null
expect 7 r experiments wait "$exp3"
has "was cancelled" "$out/err"
r experiments resume "$exp3" | grep -Eq "queued|running" || fail "experiments resume"
r experiments cancel "$exp3" >/dev/null
r experiments list | grep -q "cancelled" || fail "experiments list"
[ "$(r experiments list --json | "$py" -c 'import json, sys; print(len(json.load(sys.stdin)["experiments"]))')" = 3 ] ||
  fail "experiments list --json"
for e in "$exp" "$exp2" "$exp3"; do r experiments delete "$e" >/dev/null; done
expect 4 r experiments show "$exp3"

# --- maps delete: refused while sessions use it (409: 4), then with them
expect 4 r maps delete 1
has "Map has sessions" "$out/err"
r maps delete 1 --with-sessions | grep -q "deleted map 1" || fail "maps delete"
[ "$(r maps list --json | field '["maps"]')" = "[]" ] || fail "the map is still listed"
echo "curio remote: every subcommand and exit status checked"
