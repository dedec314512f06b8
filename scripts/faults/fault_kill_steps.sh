# kill -9 while several sessions step (budget mode): after a restart each is
# back, interrupted, with the steps it had stored; resumed, each finishes, and
# its results are byte-identical to an uninterrupted run's with the same seed.
kill_steps_request() {  # the Nth session's request
  echo "{\"planner\":\"topic-perplexity\",\"steps\":100,\"budget\":50000,\"period_ms\":100,\"K\":4,\"seed\":$((10 + $1))}"
}
fault_kill_steps() {
  local data="$FAULTS_WORK/kill-steps" n sid seen=() ids=()
  reference_runs steps small "$(kill_steps_request 1)" "$(kill_steps_request 2)" "$(kill_steps_request 3)"
  start_server "$data" || die "server did not start: $(cat "$SERVER_LOG")"
  store_small_map "$data"
  for n in 1 2 3; do
    ids+=("$(create_session "$(kill_steps_request "$n" | jq -c --argjson m "$SMALL_ID" '.map_id = $m')")") || die "session refused"
  done
  wait_until 60 all_stepped 10 "${ids[@]}" || die "the sessions did not take 10 steps each in 60 s"
  for sid in "${ids[@]}"; do seen+=("$(session_field "$sid" steps_done)"); done
  kill9_server
  note "killed the server with sessions ${ids[*]} at steps ${seen[*]} of 100"
  for n in 0 1 2; do [ "${seen[$n]}" -lt 100 ] || die "session ${ids[$n]} finished before the kill: make the run longer"; done

  start_server "$data" || die "server did not restart: $(cat "$SERVER_LOG")"
  wait_restored 60; check kill-steps/restored "the stored sessions are rebuilt within 60 s (health: sessions_restored)" $?
  for n in 0 1 2; do
    sid="${ids[$n]}"
    check_eq "kill-steps/$sid-interrupted" "session $sid's state after the restart" interrupted "$(session_field "$sid" state)"
    local back; back="$(session_field "$sid" steps_done)"
    [ "$back" -ge $((seen[n] - 1)) ] 2>/dev/null
    check "kill-steps/$sid-steps-kept" "session $sid came back at step $back, seen at ${seen[$n]} before the kill (the step in flight may be lost)" $?
    api POST "/api/sessions/$sid/resume" >/dev/null
  done
  for n in 0 1 2; do
    sid="${ids[$n]}"
    wait_until 120 results_ready "$sid"
    check_eq "kill-steps/$sid-finished" "session $sid resumed, within 120 s" "finished true" \
      "$(session_field "$sid" state) $(session_field "$sid" results_ready)"
    check_same_results "kill-steps/$sid" "$sid" "$FAULTS_WORK/reference-steps-$((n + 1))"
  done
  check_small_map_intact kill-steps "$data"
  check_no_temporaries kill-steps/no-temporaries "$data"
  stop_server
}
all_stepped() {  # all_stepped MIN-STEPS SESSION-ID...
  local min="$1" sid; shift
  for sid in "$@"; do [ "$(session_field "$sid" steps_done)" -ge "$min" ] 2>/dev/null || return 1; done
}
