#!/usr/bin/env bash
# End-to-end check of the `curio` command line: the demo writes every promised
# file, learns the planted topics, gives the same model on every kernel, and
# bad flags fail with a clear message.
set -euo pipefail
curio="$1"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

"$curio" world --out "$out/world" --cols 16 --rows 12 --cell-px 4 --world-topics 3 --words-per-cell 20 --seed 3
for f in topics.png labels.png world.json; do test -s "$out/world/$f" || { echo "missing world/$f"; exit 1; }; done
grep -q '"cols": 16' "$out/world/world.json"

"$curio" demo --out "$out/demo" --cols 24 --rows 24 --cell-px 4 --world-topics 3 --world-alpha 0.01 \
  --world-delta 1 --words-per-cell 60 --vocab 300 --sweeps 150 --tolerance 0 --seed 2 2>"$out/stderr"
for f in truth.png learned.png learned_labels.png model.curio summary.json; do
  test -s "$out/demo/$f" || { echo "missing demo/$f"; exit 1; }
done
head -c 17 "$out/demo/model.curio" | grep -q 'curio-topic-model'
grep -q 'learning' "$out/stderr"  # the progress indicator
nmi=$(sed -n '/"words_vs_truth"/,/}/p' "$out/demo/summary.json" | sed -n 's/.*"nmi": \([0-9.]*\).*/\1/p')
awk -v n="$nmi" 'BEGIN { exit !(n >= 0.8) }' || { echo "demo NMI $nmi < 0.8"; exit 1; }

# Every kernel learns the same model from the same seed; the summary names the kernel.
small=(--cols 12 --rows 12 --cell-px 4 --world-topics 3 --words-per-cell 30 --vocab 200 --sweeps 20 --seed 5)
"$curio" demo --out "$out/k-default" "${small[@]}" 2>/dev/null >/dev/null
"$curio" --kernel portable demo --out "$out/k-portable" "${small[@]}" 2>/dev/null >/dev/null
CURIO_KERNEL=portable "$curio" demo --out "$out/k-env" "${small[@]}" 2>/dev/null >/dev/null
grep -q '"kernel": "portable"' "$out/k-portable/summary.json" || { echo "summary lacks the kernel"; exit 1; }
grep -q '"kernel": "portable"' "$out/k-env/summary.json" || { echo "CURIO_KERNEL not used"; exit 1; }
grep -q '"kernel": "' "$out/k-default/summary.json"
cmp "$out/k-default/model.curio" "$out/k-portable/model.curio" || { echo "kernels learned different models"; exit 1; }

# An unknown or unsupported kernel stops the run and names the choices.
if "$curio" --kernel avx1024 world --out "$out/x" 2>"$out/err"; then echo "accepted --kernel avx1024"; exit 1; fi
grep -q "avx512, avx2, portable" "$out/err" || { echo "error does not list the kernels:"; cat "$out/err"; exit 1; }
if CURIO_KERNEL=fast "$curio" world --out "$out/x" 2>"$out/err"; then echo "accepted CURIO_KERNEL=fast"; exit 1; fi
grep -q "CURIO_KERNEL 'fast'" "$out/err" || { echo "error does not name CURIO_KERNEL:"; cat "$out/err"; exit 1; }

if "$curio" demo --out "$out/bad" --topics 0 2>"$out/err"; then echo "accepted --topics 0"; exit 1; fi
grep -q -- "--topics" "$out/err" || { echo "error does not name the flag:"; cat "$out/err"; exit 1; }
echo "curio CLI: all checks passed"
