#!/usr/bin/env bash
# Fetches the real imagery Curio's tests and demo use, from Debian packages,
# without installing them (apt-get download + dpkg-deb -x), into var/data/:
#   photos/    real photographs from python3-skimage — vocabulary training only
#   textures/  tileable texture photographs from gimp-data — mosaics for tests
#   maps/      NASA Blue Marble from marble-qt-data — a demo map
# Safe to re-run; does nothing once var/data/.complete exists.
set -euo pipefail
cd "$(dirname "$0")/.."
out=var/data
[ -f "$out/.complete" ] && { echo "fetch-data: $out is complete"; exit 0; }
cache=var/cache/debs
mkdir -p "$cache" "$out/photos" "$out/textures" "$out/maps"
packages=(python3-skimage gimp-data marble-qt-data)
(
  cd "$cache"
  for p in "${packages[@]}"; do
    ls "${p}"_*.deb >/dev/null 2>&1 || apt-get download "$p" 2>&1 | grep -v "^W: Download is performed unsandboxed" || true
    ls "${p}"_*.deb >/dev/null 2>&1 || { apt-get update -qq && apt-get download "$p"; }
  done
)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for p in "${packages[@]}"; do dpkg-deb -x "$cache/${p}"_*.deb "$tmp/$p"; done

sk="$tmp/python3-skimage/usr/lib/python3/dist-packages/skimage/data"
for f in astronaut.png coffee.png chelsea.png rocket.jpg motorcycle_left.png motorcycle_right.png \
         hubble_deep_field.jpg coins.png camera.png ihc.png; do
  cp "$sk/$f" "$out/photos/"
done
pat="$tmp/gimp-data/usr/share/gimp/2.0/patterns"
for f in Stone/granite1 Stone/rock Stone/slate Stone/ground1 Stone/cracked Stone/stone33 Wood/walnut Wood/bark \
         Wood/wood1 Plant/leaves Water/ice Water/rain Fabric/burlap Paper/crinklepaper Animal/leather Sky/sky; do
  cp "$pat/$f.pat" "$out/textures/$(echo "$f" | tr '/' '_').pat"
done
cp "$tmp/marble-qt-data/usr/share/marble/data/maps/earth/bluemarble/bluemarble.jpg" "$out/maps/"
{
  echo "python3-skimage photographs, gimp-data patterns and the marble-qt-data Blue Marble map,"
  echo "extracted by scripts/fetch-data.sh from:"
  ls "$cache"
} > "$out/PROVENANCE"
touch "$out/.complete"
echo "fetch-data: wrote $out ($(find "$out" -type f | wc -l) files)"
