# A data folder on a read-only mount (a tmpfs remounted ro, holding a store
# with a map): the server must not start half-working; it exits 1 with one
# line naming the path and the cause - after a clean stop, after a crash (the
# store's -wal and -shm left), with a temporary it cannot clean, and for a
# folder it would have to create. The map's bytes stay as they were.
fault_read_only() {
  local mnt="$FAULTS_WORK/ro-mount" data
  data="$mnt/data"
  mount_tmpfs "$mnt" 8m
  start_server "$data" || die "server did not start: $(cat "$SERVER_LOG")"
  store_small_map "$data"
  stop_server
  read_only_start clean-stop "$data" "$mnt"
  start_server "$data" || die "server did not restart read-write: $(cat "$SERVER_LOG")"
  kill9_server
  read_only_start after-crash "$data" "$mnt"
  touch "$data/tmp/upload-1-1.tmp"
  read_only_start with-temporary "$data" "$mnt"
  rm -f "$data/tmp/upload-1-1.tmp"
  read_only_start missing-folder "$mnt/never-made" "$mnt"
  check_eq read-only/map-unchanged "sha256 of the stored map" "$SMALL_SHA" "$(sha "$data/maps/$SMALL_ID/map.png")"
}
# Remounts MNT read-only, starts a server on DATA, remounts read-write.
read_only_start() {  # read_only_start CASE DATA MNT
  local status lines
  mount -o remount,ro "$3" || die "cannot remount $3 read-only"
  if start_server "$2"; then
    sleep 2  # a server that started must not die of it
    status="started; $(server_alive && echo "still up" || echo "then died")"
    kill9_server
  else
    status="exit $SERVER_STATUS"
  fi
  mount -o remount,rw "$3" || die "cannot remount $3 read-write"
  lines="$(wc -l <"$SERVER_LOG")"
  check_eq "read-only/$1-exits" "a start on a read-only folder ($1)" "exit 1" "$status"
  [ "$lines" -eq 1 ] && grep -q "$2" "$SERVER_LOG" && grep -q "Read-only file system" "$SERVER_LOG"
  check "read-only/$1-says-why" "one line naming $2 and the cause, Read-only file system ($lines lines: $(head -c 400 "$SERVER_LOG" | tr '\n' '|'))" $?
}
