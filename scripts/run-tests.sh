#!/usr/bin/env bash
# Every test: install (with Chromium for the browser tests and clang for the
# sanitizers), the pinned npm packages (playwright-core), fetch the test imagery,
# build, run the whole CTest suite, then the sanitizer stage (scripts/sanitize.sh ci):
# the fuzz targets, bounded in time, and the whole suite again under ASan+UBSan in
# build-asan/, then the concurrent parts under TSan in build-tsan/.
# Benchmarks are built (so they keep compiling) but not run; see README
# "Performance". Browser screenshots land in build/web-artifacts/.
# With --image, also the container image's build and smoke test
# (docker/test-image.sh, CTest label "docker"; about 20 minutes more, so not in CI:
# docs/container.md).
set -euo pipefail
cd "$(dirname "$0")/.."
image=OFF
case "${1:-}" in
  --image) image=ON ;;
  "") ;;
  *) echo "usage: scripts/run-tests.sh [--image]" >&2; exit 2 ;;
esac
if [ $image = ON ]; then scripts/install-deps.sh --test --container; else scripts/install-deps.sh --test; fi
npm ci --no-audit --no-fund
scripts/fetch-data.sh
scripts/build.sh "-DCURIO_TEST_IMAGE=$image"
ctest --test-dir build --output-on-failure --parallel "$(nproc)" --timeout 600
scripts/sanitize.sh ci
