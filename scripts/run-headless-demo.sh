#!/usr/bin/env bash
# The main job: install, fetch the imagery, build, then
#  1. generate a world from the paper's generative process, learn its terrain
#     topics and write the labelled map to out/demo/world/;
#  2. build a mosaic of real texture photographs with exact labels, extract its
#     ORB and texton words, learn its terrains and write out/demo/mosaic/;
#  3. learn the terrains of NASA's Blue Marble into out/demo/bluemarble/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/fetch-data.sh
scripts/build.sh
curio=build/tools/curio/curio
$curio demo --out out/demo/world "$@"
t=var/data/textures
$curio mosaic --textures $t/Plant_leaves.pat $t/Wood_walnut.pat $t/Stone_granite1.pat $t/Water_ice.pat \
  --cols 64 --rows 64 --cell-px 16 --world-alpha 0.01 --seed 4 --out out/demo/mosaic
$curio words --map out/demo/mosaic/mosaic.png --labels out/demo/mosaic/labels.png --learn 5 --seed 4 \
  --out out/demo/mosaic
# 3. NASA Blue Marble (no ground truth): its terrains as the words see them.
$curio words --map var/data/maps/bluemarble.jpg --cell-px 16 --learn 8 --seed 1 --out out/demo/bluemarble
echo "demo: see out/demo/world/{truth,learned}.png, out/demo/mosaic/{mosaic,learned}.png, out/demo/bluemarble/learned.png"
