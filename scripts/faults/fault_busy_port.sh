# A second server on a port already in use exits 1 with one line saying so;
# the first goes on serving.
fault_busy_port() {
  local first_pid first_base port status lines
  start_server "$FAULTS_WORK/busy-port-1" || die "server did not start: $(cat "$SERVER_LOG")"
  first_pid="$SERVER_PID"; first_base="$BASE"; port="${BASE##*:}"
  "$CURIO_SERVER" --port "$port" --data "$FAULTS_WORK/busy-port-2" >"$FAULTS_WORK/busy.out" 2>"$FAULTS_WORK/busy.err" &
  local second=$!
  FAULTS_PIDS+=("$second")
  wait_until 20 bash -c "! kill -0 $second 2>/dev/null"
  wait "$second"; status=$?
  lines="$(cat "$FAULTS_WORK/busy.out" "$FAULTS_WORK/busy.err" | wc -l)"
  check_eq busy-port/exits "exit status of a second server on port $port" 1 "$status"
  [ "$lines" -eq 1 ] && grep -qi "in use" "$FAULTS_WORK/busy.err" && grep -q "$port" "$FAULTS_WORK/busy.err"
  check busy-port/says-why "one line naming the port and 'in use' ($lines lines: $(cat "$FAULTS_WORK/busy.err" | tr '\n' '|'))" $?
  check_eq busy-port/first-serves "GET /api/health on the first server" 200 "$(curl -s -o /dev/null -w '%{http_code}' "$first_base/api/health")"
  SERVER_PID="$first_pid"
  stop_server
}
