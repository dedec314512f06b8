# Sourced by docker/test-image.sh: runs a built image, in one of two ways.
#  podman: `podman run`, as a user would (-p 127.0.0.1:PORT:8080, a folder of
#    ours on its VOLUME). On this sandbox's host Podman's defaults fail (crun
#    refuses its hybrid cgroup hierarchy, and podman asks for rlimits above its
#    hard limits), so it runs with runc and lower rlimits.
#  chroot: where no container can start, the image is mounted read-only
#    (`podman image mount`) and its entrypoint run under chroot as its user,
#    with its environment and working folder, our folder bound on its VOLUME,
#    /proc, /dev and a tmpfs /tmp; it shares this machine's network, so it
#    listens on 0.0.0.0 here too (with its token and Host check on).
# Both read the image's configuration the same way. Needs scripts/faults/lib.sh
# (check, wait_until, own_kill) and $PODMAN_CMD; $IMAGE_RUNNER picks the way.

IMAGE_MOUNTS=()  # chroot: mounts under the image's root, unmounted at exit (last first)
CONTAINER="curio-image-test-$$"
# Podman asks for 1048576 open files and as many processes; this sandbox refuses
# more than its hard limit of files, and more than about 20000 processes.
PODMAN_RUN_OPTIONS=(--runtime runc --ulimit "nofile=$(ulimit -Hn):$(ulimit -Hn)" --ulimit nproc=4096:4096)

image_field() {  # image_field IMAGE GO-TEMPLATE
  "${PODMAN_CMD[@]}" image inspect --format "$2" "$1"
}

# Whether `podman run` can start a container of IMAGE here.
podman_can_run() {  # podman_can_run IMAGE
  timeout 60 "${PODMAN_CMD[@]}" run --rm "${PODMAN_RUN_OPTIONS[@]}" --entrypoint /bin/true "$1" >/dev/null 2>&1
}

# Mounts IMAGE read-only and reads what a runtime takes from its configuration:
# sets IMAGE, IMAGE_ROOT, IMAGE_USER, IMAGE_UID, IMAGE_GID, IMAGE_WORKDIR,
# IMAGE_ENV and IMAGE_ENTRYPOINT (arrays), IMAGE_VOLUME, IMAGE_HEALTH (the
# HEALTHCHECK's shell command); prepares VOLUME-DIR for it and IMAGE_TMP (its /tmp).
open_image() {  # open_image IMAGE VOLUME-DIR
  local config entry
  IMAGE="$1" IMAGE_DATA="$2"
  IMAGE_ROOT="$("${PODMAN_CMD[@]}" image mount "$IMAGE")" || return 1
  config="$("${PODMAN_CMD[@]}" image inspect "$IMAGE" | jq '.[0]')"
  IMAGE_USER="$(jq -r '.Config.User // ""' <<<"$config")"
  IMAGE_WORKDIR="$(jq -r '.Config.WorkingDir // "/"' <<<"$config")"
  mapfile -t IMAGE_ENV < <(jq -r '.Config.Env[]?' <<<"$config")
  mapfile -t IMAGE_ENTRYPOINT < <(jq -r '(.Config.Entrypoint // []) + (.Config.Cmd // []) | .[]' <<<"$config")
  IMAGE_VOLUME="$(jq -r '.Config.Volumes // {} | keys | join(" ")' <<<"$config")"
  # The Docker format keeps HEALTHCHECK as ["CMD-SHELL", command].
  IMAGE_HEALTH="$(jq -r '(.Config.Healthcheck // .Healthcheck // {}).Test // [] | if .[0] == "CMD-SHELL" then .[1] else "" end' <<<"$config")"
  entry="$(awk -F: -v u="$IMAGE_USER" '$1 == u || $3 == u { print $3 ":" $4; exit }' "$IMAGE_ROOT/etc/passwd")"
  [ -n "$entry" ] || { echo "the image's user '$IMAGE_USER' is not in its /etc/passwd" >&2; return 1; }
  IMAGE_UID="${entry%%:*}" IMAGE_GID="${entry##*:}"
  [ -d "$IMAGE_ROOT$IMAGE_VOLUME" ] || { echo "the image's VOLUME '$IMAGE_VOLUME' is no folder in it" >&2; return 1; }
  install -d -o "$IMAGE_UID" -g "$IMAGE_GID" -m 0750 "$IMAGE_DATA"
  if [ "$IMAGE_RUNNER" = podman ]; then
    IMAGE_TMP="$FAULTS_WORK/image-tmp"
    install -d -m 1777 "$IMAGE_TMP"
    return 0
  fi
  IMAGE_TMP="$IMAGE_ROOT/tmp"
  image_mount --bind "$IMAGE_DATA" "$IMAGE_ROOT$IMAGE_VOLUME" &&
    image_mount -t proc proc "$IMAGE_ROOT/proc" &&
    image_mount --bind /dev "$IMAGE_ROOT/dev" &&
    image_mount -t tmpfs -o size=256m,mode=1777 curio-image-tmp "$IMAGE_ROOT/tmp"
}
image_mount() {  # image_mount MOUNT-ARGS... TARGET
  mount "$@" || return 1
  IMAGE_MOUNTS+=("${*: -1}")
}
close_image() {
  local i p
  "${PODMAN_CMD[@]}" rm -f "$CONTAINER" >/dev/null 2>&1
  # Whatever still runs chrooted into the mounted image is this run's.
  if [ -n "${IMAGE_ROOT:-}" ]; then
    for p in /proc/[0-9]*; do [ "$(readlink "$p/root" 2>/dev/null)" = "$IMAGE_ROOT" ] && kill -KILL "${p#/proc/}" 2>/dev/null; done
  fi
  for ((i = ${#IMAGE_MOUNTS[@]} - 1; i >= 0; i--)); do umount "${IMAGE_MOUNTS[i]}" 2>/dev/null || umount -l "${IMAGE_MOUNTS[i]}"; done
  IMAGE_MOUNTS=()
  [ -n "${IMAGE_ROOT:-}" ] && "${PODMAN_CMD[@]}" image unmount "$IMAGE" >/dev/null 2>&1
  IMAGE_ROOT=""
}

# Runs a command in the image as its user, with its environment (plus the
# NAME=VALUE words given before the command) and its /tmp, in its WORKDIR.
in_image() {  # in_image [NAME=VALUE...] COMMAND...
  local env=()
  while [[ "${1:-}" =~ ^[A-Z_]+= ]]; do env+=("$1"); shift; done
  if [ "$IMAGE_RUNNER" = podman ]; then
    local e flags=()
    for e in "${env[@]}"; do flags+=(-e "$e"); done
    "${PODMAN_CMD[@]}" run --rm -i "${PODMAN_RUN_OPTIONS[@]}" "${flags[@]}" -v "$IMAGE_TMP:/tmp" \
      --entrypoint "$1" "$IMAGE" "${@:2}"
  else
    chroot --userspec="$IMAGE_UID:$IMAGE_GID" --groups="$IMAGE_GID" "$IMAGE_ROOT" \
      /usr/bin/env -i -C "$IMAGE_WORKDIR" "${IMAGE_ENV[@]}" "${env[@]}" "$@"
  fi
}
# The image's HEALTHCHECK, as a runtime runs it, on the running server; its exit status.
image_healthy() {
  if [ "$IMAGE_RUNNER" = podman ]; then
    "${PODMAN_CMD[@]}" healthcheck run "$CONTAINER" >/dev/null 2>&1
  else
    in_image CURIO_PORT="$IMAGE_PORT" /bin/sh -c "$IMAGE_HEALTH" >/dev/null 2>&1
  fi
}

# Starts the image's entrypoint, reached at 127.0.0.1:IMAGE_PORT; sets
# SERVER_PID (as this machine sees it), BASE, SERVER_LOG (stderr; .out: stdout).
start_image_server() {
  SERVER_LOG="$FAULTS_WORK/server-$((++FAULTS_STARTS)).log"
  if [ "$IMAGE_RUNNER" = podman ]; then
    # No systemd here for the periodic checks: image_healthy runs the check itself.
    "${PODMAN_CMD[@]}" run -d --name "$CONTAINER" --health-interval disable "${PODMAN_RUN_OPTIONS[@]}" -p "127.0.0.1:$IMAGE_PORT:8080" \
      -v "$IMAGE_DATA:$IMAGE_VOLUME" -v "$IMAGE_TMP:/tmp" "$IMAGE" >/dev/null 2>"$SERVER_LOG" || return 1
    wait_until 60 container_said_something
    SERVER_PID="$(image_field_of_container '{{.State.Pid}}')"
  else
    # A simple command, not in_image: $! must be the process that becomes the server.
    chroot --userspec="$IMAGE_UID:$IMAGE_GID" --groups="$IMAGE_GID" "$IMAGE_ROOT" /usr/bin/env -i -C "$IMAGE_WORKDIR" \
      "${IMAGE_ENV[@]}" CURIO_PORT="$IMAGE_PORT" "${IMAGE_ENTRYPOINT[@]}" >"$SERVER_LOG.out" 2>"$SERVER_LOG" &
    SERVER_PID=$!
    FAULTS_PIDS+=("$SERVER_PID")
    wait_until 60 server_said_something
  fi
  grep -q "listening on" "$SERVER_LOG.out" || { echo "the image's server did not start: $(cat "$SERVER_LOG")" >&2; return 1; }
  BASE="http://127.0.0.1:$IMAGE_PORT"
  # Published ports may take a moment after the server listens.
  wait_until 30 curl -sf -o /dev/null "$BASE/api/health"
}
image_field_of_container() { "${PODMAN_CMD[@]}" container inspect --format "$1" "$CONTAINER"; }
container_said_something() {
  "${PODMAN_CMD[@]}" logs "$CONTAINER" >"$SERVER_LOG.out" 2>"$SERVER_LOG"
  grep -q "listening on" "$SERVER_LOG.out" || [ "$(image_field_of_container '{{.State.Running}}')" != true ]
}
stop_image_server() {
  if [ "$IMAGE_RUNNER" = podman ]; then
    "${PODMAN_CMD[@]}" stop -t 20 "$CONTAINER" >/dev/null 2>&1
    "${PODMAN_CMD[@]}" logs "$CONTAINER" >"$SERVER_LOG.out" 2>"$SERVER_LOG"
    "${PODMAN_CMD[@]}" rm -f "$CONTAINER" >/dev/null 2>&1
  else
    stop_server
  fi
}

# A TCP port nobody listens on now (the kernel's choice).
free_port() { python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
