# kill -9 while a large map is being uploaded slowly (curl --limit-rate): after
# a restart the half upload is neither a map nor a file, the map acknowledged
# before it is byte-identical, and the server takes uploads again.
fault_kill_upload() {
  local data="$FAULTS_WORK/kill-upload" curl_pid spooled status
  need_map large
  start_server "$data" || die "server did not start: $(cat "$SERVER_LOG")"
  store_small_map "$data"
  curl -s -o /dev/null -w '%{http_code}' --limit-rate 1M -X POST --data-binary "@$(map_file large)" \
    "$BASE/api/maps?name=killed" >"$FAULTS_WORK/killed-upload.status" 2>/dev/null &
  curl_pid=$!
  FAULTS_PIDS+=("$curl_pid")
  wait_until 30 spool_has_grown "$data" 2000000 || die "the upload did not start spooling in 30 s"
  spooled="$(du -b "$data"/tmp/*.tmp | awk '{s += $1} END {print s}')"
  kill9_server
  wait "$curl_pid"
  status="$(cat "$FAULTS_WORK/killed-upload.status")"
  note "killed the server with $spooled of $(stat -c %s "$(map_file large)") bytes spooled; the client saw status '$status'"
  [[ "$status" != 2* ]]; check kill-upload/not-acknowledged "the killed upload was never answered 2xx (status '$status')" $?

  start_server "$data" || die "server did not restart: $(cat "$SERVER_LOG")"
  local said; said="$(grep -o 'removed [0-9]* temporary files' "$SERVER_LOG")"
  [ "$said" = "removed 1 temporary files" ]
  check kill-upload/cleaned-at-start "the restart logs that it removed the spooled upload ('$said')" $?
  check_no_temporaries kill-upload/no-temporaries "$data"
  check_eq kill-upload/no-half-map "maps listed after the restart" "$SMALL_ID" "$(get_json /api/maps | jq -r '[.maps[].id] | join(",")')"
  check_eq kill-upload/no-half-file "map folders in the store" "$SMALL_ID" "$(ls "$data/maps" | paste -sd,)"
  check_small_map_intact kill-upload "$data"
  local id; id="$(upload_map large)"
  [ -n "$id" ] && wait_until 90 map_settled "$id"
  check_eq kill-upload/accepts-again "the same upload after the restart, then extracted" "ready" "$(map_field "${id:-0}" status)"
  check_eq kill-upload/stored-whole "sha256 of the re-uploaded map as stored" "$(sha "$(map_file large)")" "$(sha "$data/maps/$id/map.png")"
  stop_server
}
spool_has_grown() {  # spool_has_grown DATA-DIR BYTES
  [ "$(du -bc "$1"/tmp/*.tmp 2>/dev/null | tail -1 | cut -f1)" -ge "$2" ] 2>/dev/null
}
