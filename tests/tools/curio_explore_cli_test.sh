#!/usr/bin/env bash
# `curio explore` and `curio sweep` end to end on a small real-texture mosaic:
# every promised file, clear errors for bad parameters, and a sharded sweep
# merging into exactly the unsharded table.
set -euo pipefail
curio="$1"
src="$2"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
t="$src/var/data/textures"
[ -f "$t/Plant_leaves.pat" ] || { echo "missing $t: run scripts/fetch-data.sh"; exit 1; }
export CURIO_CACHE_DIR="$out/cache"

"$curio" mosaic --textures "$t/Plant_leaves.pat" "$t/Water_ice.pat" "$t/Stone_granite1.pat" \
  --cols 20 --rows 20 --cell-px 16 --world-alpha 0.01 --seed 2 --out "$out/m" >/dev/null
map="$out/m/mosaic.png"
labels="$out/m/labels.png"

"$curio" explore --map "$map" --labels "$labels" -K 4 --planner topic-perplexity --steps 30 --budget 20000 \
  --seed 7 --out "$out/e" >"$out/log" 2>&1
for f in summary.json path.csv labelling.png truth.png path.png model.curio; do
  test -s "$out/e/$f" || { echo "missing explore/$f"; cat "$out/log"; exit 1; }
done
grep -q '"vs_truth"' "$out/e/summary.json"
grep -q '"planner": "topic-perplexity"' "$out/e/summary.json"
grep -q '"batch_vs_truth"' "$out/e/summary.json"
test "$(wc -l <"$out/e/path.csv")" -eq 31
ls "$out/cache"/zb-*.labels >/dev/null  # Z_b was cached

# The same seed in budget mode gives the same path.
"$curio" explore --map "$map" -K 4 --steps 30 --budget 20000 --seed 7 --no-batch --out "$out/e2" >/dev/null 2>&1
cut -d, -f1-7 "$out/e/path.csv" >"$out/p1"
cut -d, -f1-7 "$out/e2/path.csv" >"$out/p2"
cmp "$out/p1" "$out/p2" || { echo "budget-mode runs differ"; exit 1; }

# And on the portable kernel (words, refinement, planning and labelling): the
# same path and the same model, with the kernel in the summary.
"$curio" explore --map "$map" -K 4 --steps 30 --budget 20000 --seed 7 --no-batch --out "$out/e3" --kernel portable \
  >/dev/null 2>&1
cut -d, -f1-7 "$out/e3/path.csv" >"$out/p3"
cmp "$out/p1" "$out/p3" || { echo "the portable kernel took another path"; exit 1; }
cmp "$out/e2/model.curio" "$out/e3/model.curio" || { echo "the portable kernel learned another model"; exit 1; }
grep -q '"kernel": "portable"' "$out/e3/summary.json" || { echo "summary lacks the kernel"; exit 1; }

if "$curio" explore --map "$map" --planner teleport --out "$out/x" 2>"$out/err"; then echo "accepted a bad planner"; exit 1; fi
grep -q "topic-perplexity" "$out/err" || { cat "$out/err"; exit 1; }
if "$curio" explore --map "$map" --param min_d2=0 --out "$out/x" 2>"$out/err"; then echo "accepted min_d2=0"; exit 1; fi
grep -q "min_d2" "$out/err" || { cat "$out/err"; exit 1; }
# The table's refusals, in the API's words, prefixed with the flag.
if "$curio" explore --map "$map" --steps 2.5 --out "$out/x" 2>"$out/err"; then echo "accepted --steps 2.5"; exit 1; fi
grep -q -- "--steps: 'steps' must be an integer in \[1, 1000000\], got '2.5'" "$out/err" || { cat "$out/err"; exit 1; }
if "$curio" explore --map "$map" --seed -1 --out "$out/x" 2>"$out/err"; then echo "accepted --seed -1"; exit 1; fi
grep -q "'seed' must be an integer" "$out/err" || { cat "$out/err"; exit 1; }
if "$curio" explore --map "$map" --param min_d3=1 --out "$out/x" 2>"$out/err"; then echo "accepted min_d3"; exit 1; fi
grep -q "did you mean 'planner_params.min_d2'" "$out/err" || { cat "$out/err"; exit 1; }

# Planner parameters in a sweep: per planner, and recorded as run.
"$curio" sweep --map "$map" -K 4 --lengths 5 --restarts 1 --budget 5000 --no-batch \
  --planners random-walk,topic-perplexity,word-perplexity:min_d2=2 --param min_d2=0.5 --out "$out/sp" >/dev/null 2>&1
python3 - "$out/sp/runs.json" <<'PY' || { echo "the sweep did not record the planner parameters it ran"; cat "$out/sp/runs.json"; exit 1; }
import json, sys
ran = json.load(open(sys.argv[1]))["planner_params"]
assert ran["topic-perplexity:min_d2=0.5"]["min_d2"] == 0.5, ran   # --param reached the planners that have it
assert ran["word-perplexity:min_d2=2"]["min_d2"] == 2, ran        # a planner's own value stays
assert ran["random-walk"] == {}, ran
PY
if "$curio" sweep --map "$map" --lengths 5 --restarts 1 --planners random-walk --param min_d2=1 --out "$out/x" 2>"$out/err"; then
  echo "accepted min_d2 for a sweep without a planner that has it"; exit 1
fi
grep -q "no planner of this sweep" "$out/err" || { cat "$out/err"; exit 1; }

common=(--map "$map" --labels "$labels" -K 4 --lengths 10,20 --restarts 2 --budget 10000 --seed 3)
"$curio" sweep "${common[@]}" --out "$out/s" >/dev/null 2>&1
for f in runs.csv runs.json mi_vs_truth.png mi_vs_truth.svg mi_vs_batch.png mi_vs_batch.svg; do
  test -s "$out/s/$f" || { echo "missing sweep/$f"; exit 1; }
done
test "$(wc -l <"$out/s/runs.csv")" -eq $((1 + 4 * 2 * 2))
"$curio" sweep "${common[@]}" --shard 0/3 --out "$out/sh" >/dev/null 2>&1
"$curio" sweep "${common[@]}" --shard 1/3 --out "$out/sh" >/dev/null 2>&1
"$curio" sweep "${common[@]}" --shard 2/3 --out "$out/sh" >/dev/null 2>&1
"$curio" sweep-merge --inputs "$out"/sh/runs-shard-*.csv --out "$out/merged" >/dev/null
cmp "$out/s/runs.csv" "$out/merged/runs.csv" || { echo "sharded sweep differs from unsharded"; exit 1; }
if "$curio" sweep "${common[@]}" --shard 3/3 --out "$out/bad" 2>"$out/err"; then echo "accepted shard 3/3"; exit 1; fi
grep -q "shard" "$out/err"
echo "curio explore/sweep CLI: all checks passed"
