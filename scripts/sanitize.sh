#!/usr/bin/env bash
# The suite under sanitizers, with clang, each in a build folder of its own:
#   scripts/sanitize.sh asan   AddressSanitizer + UndefinedBehaviorSanitizer, the whole suite,
#                              plus the fuzz targets (CURIO_FUZZ_SECONDS each, default 30)
#   scripts/sanitize.sh ci     the bounded part of asan that scripts/run-tests.sh (CI) runs: only
#                              the fuzz targets and server_test are built; every regression input
#                              and seed is replayed, each fuzzer runs CURIO_FUZZ_SECONDS (default
#                              30), then server_test's tests (about 10 minutes on 2 cores: docs/fuzzing.md)
#   scripts/sanitize.sh tsan   ThreadSanitizer, the concurrent parts: sessions, viewers, the
#                              scheduler, results and shutdown (server_test), experiments
#                              (experiment_test) and the refiner (core_model_test)
# Any report fails the run. Run scripts/install-deps.sh --test first (clang is in it).
set -euo pipefail
cd "$(dirname "$0")/.."
kind=${1:?usage: scripts/sanitize.sh asan|ci|tsan}
jobs=$(nproc)
export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer TSAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer
# Line tables are all a report needs: full debug info costs a third more compile time.
flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only -DNDEBUG"
       -DCMAKE_CXX_COMPILER=clang++ -DCURIO_BUILD_BENCH=OFF)
asan_build() {
  cmake -S . -B build-asan -G Ninja "${flags[@]}" -DCURIO_SANITIZE=address,undefined -DCURIO_FUZZ=ON \
    -DCURIO_FUZZ_SECONDS="${CURIO_FUZZ_SECONDS:-30}"
  cmake --build build-asan --parallel "$jobs" "$@"
  # Leaks are reported at exit; Chromium's own processes are not ours to check.
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
}
case "$kind" in
  asan)
    asan_build
    ctest --test-dir build-asan --output-on-failure --parallel "$jobs" --timeout 1200
    ;;
  ci)
    fuzzers=(fuzz_request_target fuzz_http_request fuzz_api_bodies fuzz_viewer_message fuzz_image_decode
             fuzz_model_file)
    asan_build --target "${fuzzers[@]}" server_test
    ctest --test-dir build-asan --output-on-failure --parallel "$jobs" -L '^fuzz$'
    # Alone after the fuzzers, which take a core each: some of these tests read the clock.
    ctest --test-dir build-asan --output-on-failure --parallel "$jobs" --timeout 600 -L '^server_test$'
    ;;
  tsan)
    cmake -S . -B build-tsan -G Ninja "${flags[@]}" -DCURIO_SANITIZE=thread
    cmake --build build-tsan --parallel "$jobs" --target server_test experiment_test core_model_test
    # One suppression, in GDAL (loaded by OpenCV), documented in the file.
    export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/tests/sanitizers/tsan.supp
    ctest --test-dir build-tsan --output-on-failure --parallel "$jobs" --timeout 1200 -L '^(server_test|experiment_test)$'
    ctest --test-dir build-tsan --output-on-failure --parallel "$jobs" --timeout 1200 -R '^(RealtimeRefiner|ContinuousRefiner)\.'
    ;;
  *) echo "usage: scripts/sanitize.sh asan|ci|tsan" >&2; exit 2 ;;
esac
