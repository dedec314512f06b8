# Sourced by docker/test-image.sh: what the smoke test checks in a built image
# (docker/image-lib.sh runs it). Each check prints PASS/FAIL with what it compared.

auth() { echo "Authorization: Bearer $TOKEN"; }

# The image as built: who runs it, where its data goes, how it is watched,
# that the dynamic linker finds every library, and that no compiler came along.
check_image_config() {  # check_image_config IMAGE
  [ -n "$IMAGE_USER" ] && [ "$IMAGE_UID" != 0 ]
  check config/user "USER is not root (USER '$IMAGE_USER', uid $IMAGE_UID)" $?
  check_eq config/volume "the image's VOLUME" /var/lib/curio "$IMAGE_VOLUME"
  [ -n "$IMAGE_HEALTH" ]; check config/healthcheck "a HEALTHCHECK command ('$IMAGE_HEALTH')" $?
  check_eq config/port "EXPOSE" '["8080/tcp"]' "$(image_field "$1" '{{json .Config.ExposedPorts}}' | jq -c 'keys')"
  local binary missing
  for binary in /opt/curio/bin/curio-server /opt/curio/bin/curio; do
    in_image ldd "$binary" >"$FAULTS_WORK/ldd.txt" 2>&1
    local ldd_status=$?
    missing="$(grep -E 'not found|not a dynamic' "$FAULTS_WORK/ldd.txt" | paste -sd' ')"
    [ $ldd_status -eq 0 ] && [ -z "$missing" ] && grep -q libopencv_core "$FAULTS_WORK/ldd.txt"
    check "config/libraries$binary" "ldd finds every library of $binary in the image${missing:+ (missing: $missing)}" $?
  done
  local tools; tools="$(cd "$IMAGE_ROOT/usr/bin" && ls g++ gcc cmake ninja apt-get 2>/dev/null | paste -sd' ')"
  check_eq config/slim "build tools in the runtime image (apt-get is the base's own)" apt-get "$tools"
}

# docker/compose.yaml builds this Dockerfile, publishes on 127.0.0.1 only, and
# keeps the data in a volume on the image's VOLUME. (No compose tool runs here.)
check_compose() {
  python3 - "$IMAGE_VOLUME" <<'PY'
import os, sys, yaml
compose = yaml.safe_load(open("docker/compose.yaml"))
service = compose["services"]["curio"]
build = service["build"]
context = os.path.normpath(os.path.join("docker", build["context"]))
assert os.path.isfile(os.path.join(context, build["dockerfile"])), "build.dockerfile is not in its context"
assert all(str(p).startswith("127.0.0.1:") for p in service["ports"]), f"a port not on 127.0.0.1: {service['ports']}"
volumes = [v.split(":") for v in service["volumes"]]
assert any(v[1] == sys.argv[1] and v[0] in compose["volumes"] for v in volumes), f"no named volume on {sys.argv[1]}"
PY
  check compose/file "compose.yaml: the Dockerfile in its context, ports on 127.0.0.1 only, a named volume on $IMAGE_VOLUME" $?
}

# The image's `curio mosaic` makes the map: four of the texture photographs
# fetched by scripts/fetch-data.sh, with their exact labels.
make_image_map() {  # -> $IMAGE_TMP/map/{mosaic,labels}.png
  local t="$CURIO_SOURCE/var/data/textures" name
  [ -f "$t/Plant_leaves.pat" ] || die "missing $t: run scripts/fetch-data.sh"
  mkdir -p "$IMAGE_TMP/textures"
  for name in Plant_leaves Water_ice Stone_granite1 Wood_walnut; do cp "$t/$name.pat" "$IMAGE_TMP/textures/"; done
  in_image curio mosaic --textures /tmp/textures/Plant_leaves.pat /tmp/textures/Water_ice.pat \
    /tmp/textures/Stone_granite1.pat /tmp/textures/Wood_walnut.pat --cols 24 --rows 24 --cell-px 16 \
    --world-alpha 0.01 --seed 3 --out /tmp/map >/dev/null
  check image-cli/mosaic "the image's curio mosaic wrote a map and its labels" $?
}

smoke_image() {  # smoke_image IMAGE
  local image="$1" volume="$FAULTS_WORK/volume" status
  IMAGE_PORT="$(free_port)"
  open_image "$image" "$volume" || die "cannot open the image: mount or configuration"
  check_image_config "$image"
  check_compose
  make_image_map

  start_image_server || die "the image's server did not start"
  check_eq server/uid "the server process's real and effective uid" "$IMAGE_UID $IMAGE_UID" \
    "$(awk '/^Uid:/ { print $2, $3 }' "/proc/$SERVER_PID/status")"
  grep -q 'listening on http://0.0.0.0:' "$SERVER_LOG.out"
  check server/bind "it listens on every interface of the container ($(head -1 "$SERVER_LOG.out"))" $?
  TOKEN="$(cat "$volume/access-token" 2>/dev/null)"
  [ ${#TOKEN} -ge 32 ] && [ "$(stat -c '%a %u' "$volume/access-token")" = "600 $IMAGE_UID" ]
  check server/token-made "a token of $((${#TOKEN} * 4)) bits made in the volume, mode 600, owned by the image's user" $?
  grep -q "?token=$TOKEN" "$SERVER_LOG"; check server/token-told "the log tells the URL with the token" $?
  ! grep -q 'WITHOUT an access token\|answering to any Host' "$SERVER_LOG"
  check server/no-warnings "the server's own warnings about open binds are not raised" $?

  wait_until 30 image_healthy; check health/healthcheck "the image's HEALTHCHECK passes" $?
  check_eq health/status "GET /api/health's status" ok "$(get_json /api/health | jq -r .status)"
  check_eq guard/no-token "an upload without the token" 401 "$(api POST '/api/maps?name=x' --data-binary @"$IMAGE_TMP/map/mosaic.png")"
  check_eq guard/other-host "an upload with the token to Host evil.example (DNS rebinding)" 421 \
    "$(api POST '/api/maps?name=x' -H "$(auth)" -H 'Host: evil.example' --data-binary @"$IMAGE_TMP/map/mosaic.png")"

  status="$(api POST '/api/maps?name=smoke' -H "$(auth)" --data-binary @"$IMAGE_TMP/map/mosaic.png")"
  check_eq upload/map "POST /api/maps with the token" 202 "$status"
  local map; map="$(body | jq -r .id)"
  check_eq upload/labels "PUT its labels" 200 "$(api PUT "/api/maps/$map/labels" -H "$(auth)" --data-binary @"$IMAGE_TMP/map/labels.png")"
  wait_until 180 map_settled "$map"
  check_eq upload/ready "the map's status after extraction (bounded: 180 s)" ready "$(map_field "$map" status)"

  local steps=6 sid
  status="$(api POST /api/sessions -H "$(auth)" -H 'Content-Type: application/json' \
    -d "{\"map_id\":$map,\"planner\":\"topic-perplexity\",\"steps\":$steps,\"budget\":20000,\"period_ms\":1,\"K\":4,\"seed\":7}")"
  check_eq session/create "POST /api/sessions (budget mode, $steps steps)" 201 "$status"
  sid="$(body | jq -r .id)"
  wait_until 180 results_ready "$sid"; check session/results "its results are ready (bounded: 180 s)" $?
  check_eq session/state "its state" finished "$(session_field "$sid" state)"
  get_json "/api/sessions/$sid/results/summary.json" >"$FAULTS_WORK/summary.json"
  check_eq results/summary-path "steps in summary.json's path" "$steps" "$(jq '.path | length' "$FAULTS_WORK/summary.json" 2>/dev/null)"
  jq -e '[.. | objects | to_entries[] | select(.key | test("^(mi|nmi)"; "i")) | .value | numbers] | length > 0 and all(. >= 0)' \
    "$FAULTS_WORK/summary.json" >/dev/null
  check results/summary-scores "summary.json has non-negative MI/NMI scores" $?
  check_eq results/path-csv "lines of path.csv (a header and one a step)" $((steps + 1)) \
    "$(get_json "/api/sessions/$sid/results/path.csv" | wc -l)"
  check_eq results/labelling-png "the first bytes of labelling.png" 89504e47 \
    "$(get_json "/api/sessions/$sid/results/labelling.png" | od -An -N4 -tx1 | tr -d ' \n')"
  [ -s "$volume/curio.sqlite" ] && [ -s "$volume/sessions/$sid/summary.json" ]
  check results/in-volume "the store and the results are in the volume (curio.sqlite, sessions/$sid/)" $?

  # Stopped, the health check fails; started again on the same volume, it keeps
  # its token, its map and its session.
  stop_image_server
  if [ "$IMAGE_RUNNER" = chroot ]; then
    ! image_healthy; check restart/unhealthy "the HEALTHCHECK command fails once the server is stopped" $?
  fi
  start_image_server || die "the image's server did not start again"
  wait_restored 60
  check_eq restart/token "the token after a restart" "$TOKEN" "$(cat "$volume/access-token")"
  check_eq restart/map "the map after a restart" ready "$(map_field "$map" status)"
  check_eq restart/session "the session after a restart" finished "$(session_field "$sid" state)"
  check_eq restart/token-works "DELETE the session with the kept token" 204 "$(api DELETE "/api/sessions/$sid" -H "$(auth)")"
  stop_image_server
  close_image
}

# An image built with CURIO_DEMO=1 uploads the demo maps into an empty store.
smoke_demo() {  # smoke_demo IMAGE
  IMAGE_PORT="$(free_port)"
  open_image "$1" "$FAULTS_WORK/demo-volume" || die "cannot open the demo image"
  [ -f "$IMAGE_ROOT/opt/curio/var/data/.complete" ]; check demo/data "the demo imagery is in the image" $?
  start_image_server || die "the demo image's server did not start"
  check_eq demo/maps "maps in a new store" 2 "$(get_json /api/maps | jq 'if type == "array" then length else (.maps // .items | length) end')"
  stop_image_server
  close_image
}
