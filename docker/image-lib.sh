# Sourced by docker/test-image.sh: runs a built image without a container
# runtime. `podman run` cannot start containers in this sandbox, so the image
# is mounted (`podman image mount`, read-only) and its entrypoint started under
# chroot as the image's user, with the image's environment and working folder,
# a folder of ours bound on its VOLUME, /proc, /dev and a tmpfs /tmp: what a
# runtime would give it, less the namespaces (it shares this machine's network,
# so it listens on 0.0.0.0 here too: with its token and Host check on).
# Needs scripts/faults/lib.sh (check, wait_until, own_kill, api) and $PODMAN_CMD.

IMAGE_MOUNTS=()  # mounts made under the image's root, unmounted at exit (last first)

image_field() {  # image_field IMAGE GO-TEMPLATE
  "${PODMAN_CMD[@]}" image inspect --format "$2" "$1"
}

# Mounts IMAGE and reads what a runtime would take from its configuration:
# sets IMAGE_ROOT, IMAGE_USER, IMAGE_UID, IMAGE_GID, IMAGE_WORKDIR, IMAGE_ENV
# (array), IMAGE_ENTRYPOINT (array), IMAGE_VOLUME (its one VOLUME), IMAGE_HEALTH
# (the HEALTHCHECK's shell command).
open_image() {  # open_image IMAGE VOLUME-DIR
  local image="$1" volume="$2" config
  IMAGE_ROOT="$("${PODMAN_CMD[@]}" image mount "$image")" || return 1
  config="$("${PODMAN_CMD[@]}" image inspect "$image" | jq '.[0]')"
  IMAGE_USER="$(jq -r '.Config.User // ""' <<<"$config")"
  IMAGE_WORKDIR="$(jq -r '.Config.WorkingDir // "/"' <<<"$config")"
  mapfile -t IMAGE_ENV < <(jq -r '.Config.Env[]?' <<<"$config")
  mapfile -t IMAGE_ENTRYPOINT < <(jq -r '(.Config.Entrypoint // []) + (.Config.Cmd // []) | .[]' <<<"$config")
  IMAGE_VOLUME="$(jq -r '.Config.Volumes // {} | keys | join(" ")' <<<"$config")"
  # The Docker format keeps HEALTHCHECK as ["CMD-SHELL", command].
  IMAGE_HEALTH="$(jq -r '(.Config.Healthcheck // .HealthCheck // {}).Test // [] | if .[0] == "CMD-SHELL" then .[1] else "" end' <<<"$config")"
  local entry
  entry="$(awk -F: -v u="$IMAGE_USER" '$1 == u || $3 == u { print $3 ":" $4; exit }' "$IMAGE_ROOT/etc/passwd")"
  IMAGE_UID="${entry%%:*}" IMAGE_GID="${entry##*:}"
  [ -n "$entry" ] || { echo "the image's user '$IMAGE_USER' is not in its /etc/passwd" >&2; return 1; }
  [ -d "$IMAGE_ROOT$IMAGE_VOLUME" ] || { echo "the image's VOLUME '$IMAGE_VOLUME' is no folder in it" >&2; return 1; }
  install -d -o "$IMAGE_UID" -g "$IMAGE_GID" -m 0750 "$volume"
  image_mount --bind "$volume" "$IMAGE_ROOT$IMAGE_VOLUME" &&
    image_mount -t proc proc "$IMAGE_ROOT/proc" &&
    image_mount --bind /dev "$IMAGE_ROOT/dev" &&
    image_mount -t tmpfs -o size=256m,mode=1777 curio-image-tmp "$IMAGE_ROOT/tmp"
}
image_mount() {  # image_mount MOUNT-ARGS... TARGET
  mount "$@" || return 1
  IMAGE_MOUNTS+=("${*: -1}")
}
close_image() {  # close_image IMAGE
  local i
  for ((i = ${#IMAGE_MOUNTS[@]} - 1; i >= 0; i--)); do umount "${IMAGE_MOUNTS[i]}" 2>/dev/null || umount -l "${IMAGE_MOUNTS[i]}"; done
  IMAGE_MOUNTS=()
  [ -n "${IMAGE_ROOT:-}" ] && "${PODMAN_CMD[@]}" image unmount "$1" >/dev/null 2>&1
  IMAGE_ROOT=""
}

# Runs a command inside the image as its user: only its own groups, only its
# environment (plus NAME=VALUE words given before the command), in its WORKDIR.
in_image() {  # in_image [NAME=VALUE...] COMMAND...
  chroot --userspec="$IMAGE_UID:$IMAGE_GID" --groups="$IMAGE_GID" "$IMAGE_ROOT" \
    /usr/bin/env -i -C "$IMAGE_WORKDIR" "${IMAGE_ENV[@]}" "$@"
}
# The image's HEALTHCHECK, as a runtime would run it; its exit status.
image_healthy() { in_image CURIO_PORT="$IMAGE_PORT" /bin/sh -c "$IMAGE_HEALTH" >/dev/null 2>&1; }

# Starts the image's entrypoint on IMAGE_PORT; sets SERVER_PID, BASE, SERVER_LOG.
start_image_server() {  # start_image_server [NAME=VALUE...]
  SERVER_LOG="$FAULTS_WORK/server-$((++FAULTS_STARTS)).log"
  in_image CURIO_PORT="$IMAGE_PORT" "$@" "${IMAGE_ENTRYPOINT[@]}" >"$SERVER_LOG.out" 2>"$SERVER_LOG" &
  SERVER_PID=$!
  FAULTS_PIDS+=("$SERVER_PID")
  wait_until 60 server_said_something || { echo "the image's server said nothing in 60 s" >&2; return 1; }
  grep -q "listening on" "$SERVER_LOG.out" || { echo "the image's server exited: $(cat "$SERVER_LOG")" >&2; return 1; }
  BASE="http://127.0.0.1:$IMAGE_PORT"
}

# A TCP port nobody listens on now (the kernel's choice).
free_port() { python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
