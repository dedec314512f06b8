# kill -9 while a large map's words are being extracted: after a restart the
# extraction runs again to the end, the map's bytes are unchanged, its
# pictures are served, and no temporary is left.
fault_kill_extraction() {
  local data="$FAULTS_WORK/kill-extraction" id progress
  need_map large
  start_server "$data" || die "server did not start: $(cat "$SERVER_LOG")"
  store_small_map "$data"
  id="$(upload_map large with-labels)" || die "the large map was not stored"
  wait_until 60 extraction_under_way "$id" || die "the extraction did not report progress in 60 s"
  progress="$(map_field "$id" progress)"
  kill9_server
  note "killed the server at extraction progress $progress of map $id"

  start_server "$data" || die "server did not restart: $(cat "$SERVER_LOG")"
  check_eq kill-extraction/restarts "map $id's status just after the restart" "extracting" "$(map_field "$id" status)"
  wait_until 120 map_settled "$id"
  check_eq kill-extraction/not-wedged "map $id's status after the restart (within 120 s)" "ready" "$(map_field "$id" status)"
  check_eq kill-extraction/map-unchanged "sha256 of the map file as stored" "$(sha "$(map_file large)")" "$(sha "$data/maps/$id/map.png")"
  check_eq kill-extraction/labels-unchanged "sha256 of its labels as stored" "$(sha "$(labels_file large)")" "$(sha "$data/maps/$id/labels.img")"
  local thumb preview
  thumb="$(api GET "/api/maps/$id/thumbnail")"; preview="$(api GET "/api/maps/$id/preview")"
  check_eq kill-extraction/pictures "GET thumbnail and preview" "200 200" "$thumb $preview"
  check_small_map_intact kill-extraction "$data"
  check_no_temporaries kill-extraction/no-temporaries "$data"
  stop_server
}
extraction_under_way() {  # the extraction has started and is not yet done
  local p; p="$(map_field "$1" progress)"
  [ "$(map_field "$1" status)" = extracting ] && awk -v p="$p" 'BEGIN { exit !(p > 0.05 && p < 0.9) }'
}
