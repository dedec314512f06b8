#!/usr/bin/env bash
# One fuzz target as a test: replay every committed regression input, then fuzz
# for a bounded time from the seed corpus (libFuzzer runs every seed and every
# input of the working corpus first). Any crash, leak, sanitizer report or
# timeout fails the test and leaves its input in the build folder (the path is
# printed): commit it under tests/fuzz/regressions/<target>/ with the fix.
#   run_fuzzer.sh FUZZER SECONDS WORK_CORPUS SEEDS REGRESSIONS [DICTIONARY...]
# Dictionaries (tests/fuzz/dictionaries/) are joined into one: libFuzzer takes one -dict.
set -euo pipefail
fuzzer=$1 seconds=$2 work=$3 seeds=$4 regressions=$5
shift 5
name=$(basename "$fuzzer")
mkdir -p "$work"
artifacts="$work/../artifacts/$name/"
mkdir -p "$artifacts"
dict=()
if [ $# -gt 0 ]; then
  joined="$work/../$name.dict"
  cat "$@" > "$joined"
  dict=(-dict="$joined")
fi
if [ -d "$regressions" ] && [ -n "$(ls -A "$regressions")" ]; then
  echo "run_fuzzer: replaying $(ls "$regressions" | wc -l) regression inputs of $name"
  "$fuzzer" -runs=1 "$regressions"/*
fi
# -timeout: an input that takes over 10 s is a hang; -rss_limit_mb: over 2 GiB is a leak or a bomb.
exec "$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 "${dict[@]}" \
  -artifact_prefix="$artifacts" "$work" "$seeds"
