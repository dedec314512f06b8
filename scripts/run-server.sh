#!/usr/bin/env bash
# The main job: install, fetch the demo imagery, build, and start curio-server
# on http://127.0.0.1:8080 with the demo maps uploaded (a texture mosaic with its
# labels, and NASA's Blue Marble), data kept in var/server/ (SQLite + files).
# Stop it with Ctrl-C. Extra arguments go to curio-server (e.g. --port 9000).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/fetch-data.sh
scripts/build.sh
exec build/server/curio-server --demo --data var/server "$@"
