# kill -9 while a finished session's results are computed on a medium map
# (Z_b batch learning, the evaluation, the pictures): after a restart the
# results are computed and are byte-identical to an uninterrupted run's.
kill_results_request() {
  echo '{"planner":"topic-perplexity","steps":12,"budget":50000,"period_ms":1,"K":4,"seed":21}'
}
fault_kill_results() {
  local data="$FAULTS_WORK/kill-results" id sid t0
  t0=$SECONDS
  reference_runs results medium "$(kill_results_request)"
  note "the uninterrupted run (extraction, 12 steps, results) took $((SECONDS - t0)) s"
  start_server "$data" || die "server did not start: $(cat "$SERVER_LOG")"
  store_small_map "$data"
  id="$(upload_map medium with-labels)" || die "the medium map was not stored"
  wait_until 120 map_settled "$id" || die "the medium map did not finish extracting in 120 s"
  # Results take about a second on this map since #13, so the kill comes at
  # the first sight of "finished" (polled every 20 ms). On a machine fast
  # enough to finish them first, the same request is tried again as a new
  # session (same seed, same results) rather than passing without a kill.
  local attempt request; request="$(kill_results_request | jq -c --argjson m "$id" '.map_id = $m')"
  for attempt in 1 2 3; do
    sid="$(create_session "$request")" || die "session refused"
    wait_until_fast 60 session_state_is "$sid" finished || die "session $sid did not finish its steps in 60 s"
    [ "$(session_field "$sid" results_ready)" = false ] && break
    note "attempt $attempt: session $sid's results were done before the kill; trying again"
    [ "$attempt" = 3 ] && die "the results were done before the kill three times: use a larger map"
  done
  kill9_server
  note "killed the server in session $sid's results; in its folder then: $(ls "$data/sessions/$sid" 2>/dev/null | paste -sd' ')"

  start_server "$data" || die "server did not restart: $(cat "$SERVER_LOG")"
  wait_restored 60; check kill-results/restored "the stored sessions are rebuilt within 60 s" $?
  check_eq kill-results/state "session $sid's state after the restart" finished "$(session_field "$sid" state)"
  wait_until 30 results_ready "$sid"
  check_eq kill-results/not-wedged "session $sid's results_ready within 30 s of the restart" true "$(session_field "$sid" results_ready)"
  local status; status="$(api GET "/api/sessions/$sid/results/summary.json")"
  check_eq kill-results/served "GET its summary.json" 200 "$status"
  check_same_results kill-results/results "$sid" "$FAULTS_WORK/reference-results-1"
  check_small_map_intact kill-results "$data"
  check_no_temporaries kill-results/no-temporaries "$data"
  stop_server
}
