#!/usr/bin/env bash
# The suite under sanitizers, with clang, each in a build folder of its own:
#   scripts/sanitize.sh asan   AddressSanitizer + UndefinedBehaviorSanitizer, the whole suite: each
#                              fuzz target replays its regression inputs and seeds and fuzzes for
#                              CURIO_FUZZ_SECONDS (default 30); then every other test, GoogleTest
#                              and the shell, browser, client and fault tests (which then drive the
#                              ASan builds of curio, curio-server and curio-load)
#   scripts/sanitize.sh tsan   ThreadSanitizer, the concurrent parts: sessions, viewers, the
#                              scheduler, results and shutdown (server_test), experiments
#                              (experiment_test) and the refiner (core_model_test)
#   scripts/sanitize.sh ci     asan, then tsan: the last step of scripts/run-tests.sh (CI); its
#                              time is in docs/fuzzing.md
# Any report fails the run. Run scripts/install-deps.sh --test first (clang is in it).
# Like every build, these are unity builds (CURIO_UNITY_BUILD): they refuse two
# same-named helpers in one folder's anonymous namespaces, which a build of one
# file a unit cannot see: name such helpers for what they do.
set -euo pipefail
cd "$(dirname "$0")/.."
kind=${1:?usage: scripts/sanitize.sh asan|tsan|ci}
jobs=$(nproc)
export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer TSAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer
# Line tables are all a report needs: full debug info costs a third more compile time.
flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only -DNDEBUG"
       -DCMAKE_CXX_COMPILER=clang++ -DCURIO_BUILD_BENCH=OFF)
asan_run() {
  cmake -S . -B build-asan -G Ninja "${flags[@]}" -DCURIO_SANITIZE=address,undefined -DCURIO_FUZZ=ON \
    -DCURIO_FUZZ_SECONDS="${CURIO_FUZZ_SECONDS:-30}"
  cmake --build build-asan --parallel "$jobs"
  # Leaks are reported at exit; Chromium's own processes are not ours to check.
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  ctest --test-dir build-asan --output-on-failure --parallel "$jobs" -L '^fuzz$'
  # After the fuzzers, which take a core each: some of these tests read the clock.
  ctest --test-dir build-asan --output-on-failure --parallel "$jobs" --timeout 1200 -LE '^fuzz$'
}
tsan_run() {
  cmake -S . -B build-tsan -G Ninja "${flags[@]}" -DCURIO_SANITIZE=thread
  cmake --build build-tsan --parallel "$jobs" --target server_test experiment_test core_model_test
  # One suppression, in GDAL (loaded by OpenCV), documented in the file.
  export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/tests/sanitizers/tsan.supp
  ctest --test-dir build-tsan --output-on-failure --parallel "$jobs" --timeout 1200 -L '^(server_test|experiment_test)$'
  ctest --test-dir build-tsan --output-on-failure --parallel "$jobs" --timeout 1200 -R '^(RealtimeRefiner|ContinuousRefiner)\.'
}
case "$kind" in
  asan) asan_run ;;
  tsan) tsan_run ;;
  ci) asan_run; tsan_run ;;
  *) echo "usage: scripts/sanitize.sh asan|tsan|ci" >&2; exit 2 ;;
esac
