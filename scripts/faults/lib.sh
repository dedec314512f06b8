# Shared by the fault scripts (sourced, not run): start and kill curio-server on
# a free loopback port with its own data folder, talk to it with curl, wait
# with a bound, and report every check as PASS/FAIL with what it compared.
# Needs: curl, jq, sha256sum, and root for the mounts (full disk, read-only).

FAULTS_FAILED=0
FAULTS_PASSED=0
FAULTS_PIDS=()    # servers and clients this run started: the only ones it ends
FAULTS_MOUNTS=()  # mounts this run made, unmounted at exit

# Checks named in $CURIO_FAULTS_KNOWN (space-separated) are known defects: a
# failure prints XFAIL and does not fail the run; a pass prints XPASS and
# does, so the marker is removed once the defect is fixed.
# Callers pass $? of the condition: WHAT must hold no $(...), which would reset it.
check() {  # check NAME WHAT CONDITION-EXIT-STATUS
  local name="$1" what="$2" ok="$3" known=0
  [[ " ${CURIO_FAULTS_KNOWN:-} " == *" $name "* ]] && known=1
  if [ "$ok" -eq 0 ] && [ $known -eq 0 ]; then
    echo "PASS $name: $what"; FAULTS_PASSED=$((FAULTS_PASSED + 1))
  elif [ "$ok" -ne 0 ] && [ $known -eq 1 ]; then
    echo "XFAIL $name (known defect): $what"
  elif [ "$ok" -eq 0 ]; then
    echo "FAIL $name: XPASS - a known defect no longer shows: drop it from CURIO_FAULTS_KNOWN ($what)"
    FAULTS_FAILED=$((FAULTS_FAILED + 1))
  else
    echo "FAIL $name: $what"; FAULTS_FAILED=$((FAULTS_FAILED + 1))
  fi
}
check_eq() {  # check_eq NAME WHAT EXPECTED SEEN
  [ "$3" = "$4" ]; check "$1" "$2 (expected '$3', seen '$4')" $?
}
note() { echo "  .. $*"; }
die() { echo "FAIL setup: $*"; FAULTS_FAILED=$((FAULTS_FAILED + 1)); exit 1; }

# Signals PID only while it is still this shell's child: a pid that ended and
# was reaped may since belong to someone else.
own_kill() {  # own_kill SIGNAL PID
  [ "$(awk '{print $4}' "/proc/$2/stat" 2>/dev/null)" = "$$" ] && kill "-$1" "$2" 2>/dev/null
  return 0
}

faults_cleanup() {
  local pid m
  for pid in "${FAULTS_PIDS[@]}"; do own_kill KILL "$pid"; wait "$pid" 2>/dev/null; done
  for m in "${FAULTS_MOUNTS[@]}"; do umount -l "$m" 2>/dev/null; done
  [ -n "${FAULTS_WORK:-}" ] && [ -z "${CURIO_FAULTS_KEEP:-}" ] && rm -rf "$FAULTS_WORK"
  return 0
}

# Waits until a command succeeds, polling every INTERVAL seconds, for at most
# SECONDS; wait_until polls every 0.1 s, wait_until_fast every 20 ms (for a kill
# that must land inside a short phase).
wait_every() {  # wait_every INTERVAL SECONDS COMMAND...
  local interval="$1" deadline=$((SECONDS + $2)); shift 2
  until "$@"; do
    [ $SECONDS -ge $deadline ] && return 1
    sleep "$interval"
  done
}
wait_until() { wait_every 0.1 "$@"; }         # wait_until SECONDS COMMAND...
wait_until_fast() { wait_every 0.02 "$@"; }   # wait_until_fast SECONDS COMMAND...

# Starts a server on a free port (--port 0; the port is read from its first
# line); sets SERVER_PID, BASE and SERVER_LOG. Returns 1 if it exited instead.
start_server() {  # start_server DATA-DIR [FLAGS...]
  local dir="$1"; shift
  SERVER_LOG="$FAULTS_WORK/server-$((++FAULTS_STARTS)).log"
  "$CURIO_SERVER" --port 0 --data "$dir" --workers 2 "$@" >"$SERVER_LOG.out" 2>"$SERVER_LOG" &
  SERVER_PID=$!
  SERVER_STARTED_AT="$(date +%s)"
  FAULTS_PIDS+=("$SERVER_PID")
  wait_until 30 server_said_something || { echo "server did not start in 30 s"; return 1; }
  if ! kill -0 "$SERVER_PID" 2>/dev/null || ! grep -q "listening on" "$SERVER_LOG.out"; then
    wait "$SERVER_PID"; SERVER_STATUS=$?
    return 1
  fi
  BASE="http://$(sed -n 's|.*listening on http://\([^ ]*\).*|\1|p' "$SERVER_LOG.out")"
  return 0
}
server_said_something() { grep -q "listening on" "$SERVER_LOG.out" || ! kill -0 "$SERVER_PID" 2>/dev/null; }

# Waits until the server's stored sessions are rebuilt (health says so).
wait_restored() {
  wait_until "${1:-60}" bash -c "curl -sf '$BASE/api/health' | jq -e '.sessions_restored == true' >/dev/null"
}

# The server process is there and not a zombie (an abort leaves one until reaped).
server_alive() { [ -r "/proc/$SERVER_PID/status" ] && ! grep -q '^State:[[:space:]]*Z' "/proc/$SERVER_PID/status"; }
# A start extracts every map's words again (the record stays "ready"
# meanwhile): done once the map's preview is newer than the server's start.
re_extracted() {  # re_extracted DATA-DIR MAP-ID
  [ "$(stat -c %Y "$1/maps/$2/preview.jpg" 2>/dev/null || echo 0)" -ge "$SERVER_STARTED_AT" ]
}
kill9_server() { own_kill KILL "$SERVER_PID"; wait "$SERVER_PID" 2>/dev/null; return 0; }
stop_server() {
  own_kill TERM "$SERVER_PID"
  wait_until 20 server_gone || own_kill KILL "$SERVER_PID"
  wait "$SERVER_PID" 2>/dev/null
  return 0
}
server_gone() { ! server_alive; }

# HTTP: api METHOD PATH [curl args...] prints the status; body prints the
# answer's body (a file, so it outlives the $(...) that api runs in).
api() {
  local method="$1" path="$2"; shift 2
  curl -s -o "$FAULTS_WORK/body" -D "$FAULTS_WORK/headers" -w '%{http_code}' -X "$method" "$@" "$BASE$path"
}
body() { cat "$FAULTS_WORK/body"; }
content_type() { tr -d '\r' <"$FAULTS_WORK/headers" | sed -n 's/^[Cc]ontent-[Tt]ype: *//p' | tail -1; }
get_json() { curl -sf "$BASE$1"; }  # get_json PATH -> body or failure
map_field() { get_json "/api/maps/$1" | jq -r ".$2"; }
session_field() { get_json "/api/sessions/$1" | jq -r ".$2"; }

map_settled() { case "$(map_field "$1" status)" in ready|failed) return 0;; esac; return 1; }
results_ready() { [ "$(session_field "$1" results_ready)" = "true" ]; }
session_state_is() { [ "$(session_field "$1" state)" = "$2" ]; }

sha() { sha256sum "$1" | cut -c1-64; }
served_sha() { curl -sf "$BASE$1" | sha256sum | cut -c1-64; }

# Temporaries a run may leave: *.tmp anywhere under the folder, anything in tmp/.
temporaries() {  # temporaries DATA-DIR -> one path a line
  find "$1" -name '*.tmp' 2>/dev/null
  find "$1/tmp" -mindepth 1 2>/dev/null
}
check_no_temporaries() {  # check_no_temporaries NAME DATA-DIR
  local left; left="$(temporaries "$2" | sort -u | paste -sd' ')"
  [ -z "$left" ]; check "$1" "no *.tmp under $2 and tmp/ empty${left:+ (left: $left)}" $?
}

# A session's summary.json without what differs between two servers' runs of
# the same request (its id, its map's id, wall-clock times and durations, and
# period_ms: the reference runs unpaced, which changes when steps happen, not
# what they compute): the rest (path, every other parameter, every score, every
# topic) must be byte-identical.
comparable_summary() {  # comparable_summary FILE
  jq -S 'del(.source, .timings_s, .started_at, .finished_at, .parameters.period_ms)' "$1"
}

# The maps every fault uses, made with the project's own `curio mosaic` from
# the texture photographs of scripts/fetch-data.sh.
make_map() {  # make_map NAME COLS ROWS SEED -> $FAULTS_WORK/maps/NAME/{mosaic,labels}.png
  local t="$CURIO_SOURCE/var/data/textures"
  [ -f "$t/Plant_leaves.pat" ] || die "missing $t: run scripts/fetch-data.sh"
  "$CURIO_CLI" mosaic --textures "$t/Plant_leaves.pat" "$t/Water_ice.pat" "$t/Stone_granite1.pat" "$t/Wood_walnut.pat" \
    --cols "$2" --rows "$3" --cell-px 16 --world-alpha 0.01 --seed "$4" --out "$FAULTS_WORK/maps/$1" >/dev/null ||
    die "curio mosaic failed for $1"
}
map_file() { echo "$FAULTS_WORK/maps/$1/mosaic.png"; }
labels_file() { echo "$FAULTS_WORK/maps/$1/labels.png"; }

# Uploads a map (and its labels); prints the new id. Fails unless both are 2xx.
upload_map() {  # upload_map NAME [with-labels]
  local status id
  status="$(api POST "/api/maps?name=$1" --data-binary "@$(map_file "$1")")"
  [[ "$status" == 2* ]] || { echo "upload of $1 answered $status: $(body)" >&2; return 1; }
  id="$(body | jq -r .id)"
  if [ "${2:-}" = with-labels ]; then
    status="$(api PUT "/api/maps/$id/labels" --data-binary "@$(labels_file "$1")")"
    [[ "$status" == 2* ]] || { echo "labels of $1 answered $status: $(body)" >&2; return 1; }
  fi
  echo "$id"
}

# Creates a session (budget mode); prints its id.
create_session() {  # create_session JSON
  local status
  status="$(api POST /api/sessions -H 'Content-Type: application/json' -d "$1")"
  [[ "$status" == 2* ]] || { echo "session $1 answered $status: $(body)" >&2; return 1; }
  body | jq -r .id
}

# The three maps, made once per run: small (384 px, 245 KB), medium (1024 px)
# and large (2560 px, about 13 MB, several seconds to extract).
need_map() {  # need_map small|medium|large
  [ -f "$(map_file "$1")" ] && return 0
  case "$1" in
    small) make_map small 24 24 3 ;;
    medium) make_map medium 64 64 4 ;;
    large) make_map large 160 160 5 ;;
  esac
}

# A fresh data folder with the small map and its labels acknowledged, their
# stored bytes checked against the files sent. Sets SMALL_ID, SMALL_SHA,
# SMALL_LABELS_SHA.
store_small_map() {  # store_small_map DATA-DIR (server running on it)
  need_map small
  SMALL_ID="$(upload_map small with-labels)" || die "the small map was not stored"
  SMALL_SHA="$(sha "$(map_file small)")"
  SMALL_LABELS_SHA="$(sha "$(labels_file small)")"
  wait_until 60 map_settled "$SMALL_ID" || die "the small map did not finish extracting in 60 s"
}
# The small map's bytes, on disk and served, are those acknowledged.
check_small_map_intact() {  # check_small_map_intact NAME DATA-DIR
  check_eq "$1/map-on-disk" "sha256 of the acknowledged map file in the store" "$SMALL_SHA" "$(sha "$2/maps/$SMALL_ID/map.png")"
  check_eq "$1/labels-on-disk" "sha256 of the acknowledged labels in the store" "$SMALL_LABELS_SHA" "$(sha "$2/maps/$SMALL_ID/labels.img")"
  check_eq "$1/map-served" "sha256 of GET /api/maps/$SMALL_ID/image" "$SMALL_SHA" "$(served_sha "/api/maps/$SMALL_ID/image")"
}

# An uninterrupted run to compare with: a server of its own, the same map and
# labels, the same session requests; each session's summary.json and path.csv
# are saved as $FAULTS_WORK/reference-TAG-N.{json,csv} (N: the request's order).
reference_runs() {  # reference_runs TAG MAP REQUEST-JSON... (map_id is filled in)
  local tag="$1" map="$2" n=0 id sid; shift 2
  need_map "$map"
  start_server "$FAULTS_WORK/reference-$tag" || die "reference server did not start: $(cat "$SERVER_LOG")"
  id="$(upload_map "$map" with-labels)" || die "reference upload failed"
  wait_until 120 map_settled "$id" || die "reference map did not finish extracting in 120 s"
  local ids=()
  for request in "$@"; do
    ids+=("$(create_session "$(jq -c --argjson m "$id" '.map_id = $m | .period_ms = 1' <<<"$request")")") ||
      die "reference session refused"
  done
  for sid in "${ids[@]}"; do
    n=$((n + 1))
    wait_until 180 results_ready "$sid" || die "reference session $sid had no results in 180 s"
    get_json "/api/sessions/$sid/results/summary.json" >"$FAULTS_WORK/reference-$tag-$n.json"
    get_json "/api/sessions/$sid/results/path.csv" >"$FAULTS_WORK/reference-$tag-$n.csv"
  done
  stop_server
}

# Compares a session's results with the reference run's: summary.json but for
# the ids, and path.csv but for its timing columns (refine_ms, plan_ms).
check_same_results() {  # check_same_results NAME SESSION-ID REFERENCE-PREFIX
  local got="$FAULTS_WORK/results-$2"
  get_json "/api/sessions/$2/results/summary.json" >"$got.json" || : >"$got.json"
  get_json "/api/sessions/$2/results/path.csv" >"$got.csv" || : >"$got.csv"
  local a b
  a="$(comparable_summary "$3.json" | sha256sum | cut -c1-16)"
  b="$(comparable_summary "$got.json" 2>/dev/null | sha256sum | cut -c1-16)"
  [ -s "$got.json" ] && [ "$a" = "$b" ]
  check "$1-summary" "session $2's summary.json (ids aside) against the uninterrupted run's (sha256 $a vs $b)" $?
  a="$(untimed_path "$3.csv" | sha256sum | cut -c1-16)"
  b="$(untimed_path "$got.csv" | sha256sum | cut -c1-16)"
  local lines; lines="$(wc -l <"$got.csv")"
  [ -s "$got.csv" ] && [ "$a" = "$b" ]
  check "$1-path" "session $2's path.csv (timings aside, $lines lines) against the uninterrupted run's (sha256 $a vs $b)" $?
}
untimed_path() {  # path.csv without the columns named *_ms
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i !~ /_ms$/) keep[i] = 1 }
           { out = ""; for (i = 1; i <= NF; i++) if (keep[i]) out = out $i ","; print out }' "$1"
}

# A tmpfs of its own (root only). A fault that needs one and cannot have it
# fails, loudly: a skipped disk test would be a test that cannot fail.
mount_tmpfs() {  # mount_tmpfs DIR SIZE
  mkdir -p "$1"
  mount -t tmpfs -o "size=$2" curio-faults "$1" 2>"$FAULTS_WORK/mount.err" ||
    die "cannot mount a $2 tmpfs at $1 ($(cat "$FAULTS_WORK/mount.err")): this fault needs root; it is NOT tested"
  FAULTS_MOUNTS+=("$1")
}
# Fills the file system holding DIR: FILE grows until the disk says no.
fill_disk() {  # fill_disk FILE
  dd if=/dev/zero of="$1" bs=64k oflag=append conv=notrunc status=none 2>/dev/null
  sync
}
