#!/usr/bin/env bash
# Every test: install, fetch the test imagery, build, run the whole CTest suite. Benchmarks are built
# (so they keep compiling) but not run; see README "Performance".
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/fetch-data.sh
scripts/build.sh
ctest --test-dir build --output-on-failure --parallel "$(nproc)" --timeout 600
