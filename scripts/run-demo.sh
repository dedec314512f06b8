#!/usr/bin/env bash
# The main job: install, build, then generate a world, learn its terrain topics
# and write the labelled map to out/demo/ (truth.png, learned.png, model, summary).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
build/tools/curio/curio demo --out out/demo "$@"
