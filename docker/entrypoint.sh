#!/bin/sh
# Starts curio-server inside its container. It listens on 0.0.0.0, every
# interface of the container, because a published port (-p 127.0.0.1:8080:8080)
# arrives on the container's own address, not on its loopback. The server
# itself only warns about that; here it is never done without:
#  - an access token for every change and every stream: $CURIO_TOKEN, or the
#    first line of the file $CURIO_TOKEN_FILE (a Docker/compose secret), or else
#    one made on the first start and kept in the volume (access-token, mode 600)
#    so it survives restarts; its URL is printed once it is made or read;
#  - a Host check against DNS rebinding: the server answers to localhost,
#    127.0.0.1 and [::1], plus the names in $CURIO_ALLOW_HOSTS (space-separated)
#    by which other machines reach it.
# Reads (the web client's pages, GETs, /api/health) stay open, as outside.
# $CURIO_DEMO=1 uploads the demo maps into an empty store (an image built with
# --build-arg CURIO_DEMO=1); arguments go to curio-server (curio-server --help).
set -eu
data=/var/lib/curio
port="${CURIO_PORT:-8080}"
say() { echo "curio-container: $*" >&2; }

if [ -z "${CURIO_TOKEN:-}" ] && [ -n "${CURIO_TOKEN_FILE:-}" ]; then
  CURIO_TOKEN="$(head -n 1 "$CURIO_TOKEN_FILE")"
  [ -n "$CURIO_TOKEN" ] || { say "$CURIO_TOKEN_FILE is empty"; exit 1; }
fi
if [ -z "${CURIO_TOKEN:-}" ]; then
  token_file="$data/access-token"
  if [ ! -s "$token_file" ]; then
    (umask 077 && od -An -N 24 -tx1 /dev/urandom | tr -d ' \n' >"$token_file.tmp" && mv "$token_file.tmp" "$token_file")
    say "made an access token, kept in the volume as $token_file"
  fi
  CURIO_TOKEN="$(cat "$token_file")"
  say "open http://localhost:$port/?token=$CURIO_TOKEN (the port as published); API clients send 'Authorization: Bearer $CURIO_TOKEN'"
fi
export CURIO_TOKEN

# Naming any host turns the check on for a wildcard bind (--allow-host).
set -- --allow-host localhost "$@"
for host in ${CURIO_ALLOW_HOSTS:-}; do set -- --allow-host "$host" "$@"; done
if [ "${CURIO_DEMO:-0}" = 1 ]; then
  [ -f /opt/curio/var/data/.complete ] || { say "CURIO_DEMO=1 but this image has no demo maps: build it with --build-arg CURIO_DEMO=1"; exit 1; }
  set -- --demo "$@"
fi
exec curio-server --bind 0.0.0.0 --port "$port" --data "$data" \
  --static /opt/curio/web --vocab /opt/curio/data/vocab --demo-data /opt/curio/var/data "$@"
