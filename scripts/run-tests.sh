#!/usr/bin/env bash
# Every test: install (with Chromium for the browser tests), the pinned npm
# packages (playwright-core), fetch the test imagery, build, run the whole CTest
# suite. Benchmarks are built (so they keep compiling) but not run; see README
# "Performance". Browser screenshots land in build/web-artifacts/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh --test
npm ci --no-audit --no-fund
scripts/fetch-data.sh
scripts/build.sh
ctest --test-dir build --output-on-failure --parallel "$(nproc)" --timeout 600
