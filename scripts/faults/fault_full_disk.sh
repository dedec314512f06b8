# A full disk (a 8 MiB tmpfs as the data folder): an upload that does not fit
# is a 507 naming the disk and leaves nothing; writes on a full disk are clear
# errors; the server restarts on the full disk (cleaning what a kill left),
# lists its maps, and takes work again once there is room.
fault_full_disk() {
  local mnt="$FAULTS_WORK/full-mount" data status
  data="$mnt/data"
  need_map large
  mount_tmpfs "$mnt" 8m
  start_server "$data" || die "server did not start: $(cat "$SERVER_LOG")"
  store_small_map "$data"

  status="$(api POST "/api/maps?name=too-large" --data-binary "@$(map_file large)")"
  check_eq full-disk/upload-refused "POST of a $(stat -c %s "$(map_file large)") byte map onto a 8 MiB disk" 507 "$status"
  check_problem full-disk/upload-says-why
  check_eq full-disk/no-half-map "maps listed after the refused upload" "$SMALL_ID" "$(get_json /api/maps | jq -r '[.maps[].id] | join(",")')"
  check_eq full-disk/no-half-file "map folders in the store" "$SMALL_ID" "$(ls "$data/maps" | paste -sd,)"
  check_no_temporaries full-disk/no-temporaries "$data"

  fill_disk "$mnt/filler"
  note "disk filled: $(df -h --output=avail "$mnt" | tail -1 | tr -d ' ') left"
  status="$(api PUT "/api/maps/$SMALL_ID/labels" --data-binary "@$(labels_file small)")"
  check_eq full-disk/labels-refused "PUT labels on the full disk" 507 "$status"
  check_problem full-disk/labels-say-why
  status="$(api POST /api/sessions -d "{\"map_id\":$SMALL_ID,\"steps\":5,\"budget\":20000}")"
  [ "$status" = 507 ] || [ "$status" = 201 ]
  check full-disk/session-create "POST /api/sessions on the full disk is stored or refused as 507, nothing else (seen $status)" $?
  [ "$status" = 507 ] && check_problem full-disk/session-says-why
  check_eq full-disk/still-serving "GET /api/health on the full disk" 200 "$(api GET /api/health)"
  check_small_map_intact full-disk "$data"

  # A kill mid-upload, then the disk filled again: the restart must clean the
  # spooled part on a full disk.
  rm -f "$mnt/filler"
  curl -s -o /dev/null --limit-rate 1M -X POST --data-binary "@$(map_file large)" "$BASE/api/maps?name=killed" &
  local curl_pid=$!
  FAULTS_PIDS+=("$curl_pid")
  wait_until 30 spool_has_grown "$data" 1000000 || die "the upload did not start spooling in 30 s"
  kill9_server
  wait "$curl_pid" 2>/dev/null
  fill_disk "$mnt/filler"
  start_server "$data"
  check full-disk/restarts-when-full "the server restarts on the full disk ($(df --output=avail "$mnt" | tail -1 | tr -d ' ') KiB free): $(head -c 300 "$SERVER_LOG")" $?
  local said; said="$(grep -o 'removed [0-9]* temporary files' "$SERVER_LOG")"
  [ "$said" = "removed 1 temporary files" ]
  check full-disk/cleaned-at-start "the restart logs that it removed the spooled upload ('$said')" $?
  check_no_temporaries full-disk/no-temporaries-after-restart "$data"
  sleep 1; wait_until 60 re_extracted "$data" "$SMALL_ID" || note "the map's words were not extracted again within 60 s"
  fill_disk "$mnt/filler"  # what the cleaning freed
  status="$(api POST "/api/maps?name=no-room" --data-binary "@$(map_file small)")"
  check_eq full-disk/still-refuses "POST of the small map while full" 507 "$status"
  check_eq full-disk/lists-maps "maps listed on the full disk" "$SMALL_ID" "$(get_json /api/maps | jq -r '[.maps[].id] | join(",")')"
  own_kill TERM "$SERVER_PID"; wait "$SERVER_PID"; status=$?
  check_eq full-disk/stops-cleanly "exit status of a SIGTERM on the full disk ($(tail -1 "$SERVER_LOG"))" 0 "$status"
  # A start on a full disk with nothing to clean; it extracts the words again.
  start_server "$data" && { wait_until 30 extracted_or_dead "$data"; sleep 0.5; server_alive; }
  local up=$?
  check full-disk/starts-when-full "a start on a full disk with nothing to clean, up once its words are extracted again: $(tail -2 "$SERVER_LOG" | tr '\n' ' ')" $up
  if [ $up -eq 0 ]; then
    check_eq full-disk/lists-maps-after-start "maps listed after a start on the full disk" "$SMALL_ID" "$(get_json /api/maps | jq -r '[.maps[].id] | join(",")')"
    check_small_map_intact full-disk-restarted "$data"
  fi

  rm -f "$mnt/filler"
  server_alive || start_server "$data" || die "no start with room made: $(cat "$SERVER_LOG")"
  local id sid
  id="$(upload_map small with-labels)"
  [ -n "$id" ] && wait_until 60 map_settled "$id"
  check_eq full-disk/accepts-again "an upload once room is made, then extracted" ready "$(map_field "${id:-0}" status)"
  sid="$(create_session "{\"map_id\":${id:-0},\"steps\":5,\"budget\":20000,\"period_ms\":1,\"K\":4}")"
  [ -n "$sid" ] && wait_until 60 results_ready "$sid"
  check_eq full-disk/runs-again "a session on it, finished with results" "finished true" \
    "$(session_field "${sid:-0}" state) $(session_field "${sid:-0}" results_ready)"
  stop_server
}
extracted_or_dead() { re_extracted "$1" "$SMALL_ID" || ! server_alive; }
# The last answer is application/problem+json whose detail names the disk.
check_problem() {  # check_problem NAME
  local type detail; type="$(content_type)"; detail="$(body | jq -r '.detail // empty' 2>/dev/null)"
  [ "$type" = application/problem+json ] && grep -qi "disk" <<<"$detail"
  check "$1" "a problem+json naming the disk (type '$type', detail '$detail')" $?
}
