#!/usr/bin/env bash
# The visual-word commands end to end on real textures (scripts/fetch-data.sh):
# mosaic → self-trained dictionary → words → learned terrains; bad maps fail
# with a message that names the problem.
set -euo pipefail
curio="$1"
src="$2"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
t="$src/var/data/textures"
[ -f "$t/Plant_leaves.pat" ] || { echo "missing $t: run scripts/fetch-data.sh"; exit 1; }

"$curio" mosaic --textures "$t/Plant_leaves.pat" "$t/Water_ice.pat" "$t/Stone_granite1.pat" \
  --cols 24 --rows 24 --cell-px 16 --world-alpha 0.01 --seed 2 --out "$out/m"
for f in mosaic.png labels.png mosaic.json; do test -s "$out/m/$f" || { echo "missing mosaic/$f"; exit 1; }; done

# A dictionary trained on the map itself.
"$curio" vocab textons --images "$out/m/mosaic.png" --centres 64 --samples 20000 --out "$out/self.dict" 2>/dev/null
head -c 23 "$out/self.dict" | grep -q 'curio-texton-dictionary'
"$curio" words --map "$out/m/mosaic.png" --labels "$out/m/labels.png" --textons "$out/self.dict" --no-orb \
  --learn 4 --sweeps 60 --out "$out/w" >"$out/log" 2>/dev/null
grep -q '"vocabulary": 64' "$out/w/words.json" || { echo "self-trained vocabulary not used"; cat "$out/w/words.json"; exit 1; }
test -s "$out/w/learned.png"
nmi=$(sed -n 's/.*NMI of the learned word labels against .*: \([0-9.]*\).*/\1/p' "$out/log")
awk -v n="$nmi" 'BEGIN { exit !(n >= 0.5) }' || { echo "NMI $nmi < 0.5"; exit 1; }

# Bad input: a zero-byte file and a truncated JPEG, each with its reason.
: >"$out/empty.png"
if "$curio" words --map "$out/empty.png" --out "$out/x" 2>"$out/err"; then echo "accepted an empty map"; exit 1; fi
grep -q "empty" "$out/err" || { cat "$out/err"; exit 1; }
head -c 2000 "$src/var/data/maps/bluemarble.jpg" >"$out/cut.jpg"
if "$curio" words --map "$out/cut.jpg" --out "$out/x" 2>"$out/err"; then echo "accepted a truncated JPEG"; exit 1; fi
grep -q "truncated" "$out/err" || { cat "$out/err"; exit 1; }
echo "curio words CLI: all checks passed"
