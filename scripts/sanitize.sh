#!/usr/bin/env bash
# The suite under sanitizers, with clang, each in a build folder of its own:
#   scripts/sanitize.sh asan   AddressSanitizer + UndefinedBehaviorSanitizer, the whole suite
#                              (the shell and browser tests drive ASan binaries too), plus the
#                              fuzz targets (CURIO_FUZZ_SECONDS each, default 30)
#   scripts/sanitize.sh ci     what scripts/run-tests.sh (CI) runs, about 13 minutes on 2 cores
#                              (docs/fuzzing.md): under ASan + UBSan every regression input and
#                              seed replayed, each fuzzer for CURIO_FUZZ_SECONDS (default 30),
#                              then every GoogleTest binary; then the tsan part
#   scripts/sanitize.sh tsan   ThreadSanitizer, the concurrent parts: sessions, viewers, the
#                              scheduler, results and shutdown (server_test), experiments
#                              (experiment_test) and the refiner (core_model_test)
# Any report fails the run. Run scripts/install-deps.sh --test first (clang is in it).
# Unity builds (16 files a unit) halve the compile time; they also refuse two
# same-named helpers in one folder's anonymous namespaces, which a normal build
# cannot see: name such helpers for what they do.
set -euo pipefail
cd "$(dirname "$0")/.."
kind=${1:?usage: scripts/sanitize.sh asan|ci|tsan}
jobs=$(nproc)
export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer TSAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer
# Line tables are all a report needs: full debug info costs a third more compile time.
flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only -DNDEBUG"
       -DCMAKE_CXX_COMPILER=clang++ -DCURIO_BUILD_BENCH=OFF -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=16)
# Every GoogleTest binary (tests/CMakeLists.txt labels each test with its binary's name).
units=(core_grid_test core_simd_test core_model_test core_world_test core_eval_test core_words_test core_explore_test
       remote_test server_test experiment_test)
units_label="^($(IFS='|'; echo "${units[*]}"))\$"
asan_build() {
  cmake -S . -B build-asan -G Ninja "${flags[@]}" -DCURIO_SANITIZE=address,undefined -DCURIO_FUZZ=ON \
    -DCURIO_FUZZ_SECONDS="${CURIO_FUZZ_SECONDS:-30}"
  cmake --build build-asan --parallel "$jobs" "$@"
  # Leaks are reported at exit; Chromium's own processes are not ours to check.
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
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
  asan)
    asan_build
    ctest --test-dir build-asan --output-on-failure --parallel "$jobs" --timeout 1200
    ;;
  ci)
    fuzzers=(fuzz_request_target fuzz_http_request fuzz_api_bodies fuzz_viewer_message fuzz_image_decode
             fuzz_model_file)
    asan_build --target "${fuzzers[@]}" "${units[@]}"
    ctest --test-dir build-asan --output-on-failure --parallel "$jobs" -L '^fuzz$'
    # After the fuzzers, which take a core each: some of these tests read the clock.
    ctest --test-dir build-asan --output-on-failure --parallel "$jobs" --timeout 600 -L "$units_label"
    tsan_run
    ;;
  tsan) tsan_run ;;
  *) echo "usage: scripts/sanitize.sh asan|ci|tsan" >&2; exit 2 ;;
esac
