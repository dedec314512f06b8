#!/usr/bin/env bash
# Makes the image docker/Dockerfile starts FROM, docker.io/library/debian:12,
# on a machine that cannot reach a registry: `debootstrap --variant=minbase
# bookworm` from the Debian mirror this machine's apt already uses (read from
# its sources, never a fixed host), cleaned as the official image is (no
# downloaded packages, no package lists: a Dockerfile's first step is
# `apt-get update`), then `podman import`ed under that name.
#
#   docker/make-base-image.sh [--cache DIR]
#
# $PODMAN is the podman command (default: podman; docker/test-image.sh passes
# one with its own storage). With --cache DIR the cleaned root file system is
# kept as DIR/debian-12-minbase.tar and reused (delete it for a fresh one).
# Needs root (debootstrap) and the debootstrap package.
set -euo pipefail
cache=""
[ "${1:-}" = "--cache" ] && cache="${2:?--cache needs a folder}"
read -r -a podman <<<"${PODMAN:-podman}"
tag=docker.io/library/debian:12

# The first URI apt fetches SUITE from, in one-line (.list) or deb822 (.sources) files.
apt_uri() {  # apt_uri SUITE
  local suite="$1" f
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [ -f "$f" ] || continue
    awk -v s="$suite" '$1 == "deb" {
        i = 2; if ($2 ~ /^\[/) { while (i <= NF && $i !~ /\]$/) i++; i++ }
        if ($(i + 1) == s) print $i }' "$f"
  done
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    awk -v s="$suite" 'BEGIN { RS = ""; FS = "\n" } {
        types = uris = suites = ""; enabled = "yes"
        for (i = 1; i <= NF; i++) {
          if ($i ~ /^#/) continue
          n = index($i, ":"); key = tolower(substr($i, 1, n - 1)); value = " " substr($i, n + 1) " "
          if (key == "types") types = value; else if (key == "uris") uris = value
          else if (key == "suites") suites = value; else if (key == "enabled") enabled = value
        }
        if (types ~ / deb / && suites ~ (" " s " ") && enabled !~ /no/) { split(uris, u, " "); print u[1] } }' "$f"
  done
}

rootfs_tar() {  # rootfs_tar FILE: debootstraps, cleans and packs the root file system
  local mirror security updates root
  mirror="$(apt_uri bookworm | head -1)"
  [ -n "$mirror" ] || { echo "make-base-image: apt has no source for bookworm in /etc/apt" >&2; return 1; }
  security="$(apt_uri bookworm-security | head -1)"
  updates="$(apt_uri bookworm-updates | head -1)"
  root="$(mktemp -d "${TMPDIR:-/tmp}/curio-debian-12.XXXXXX")"
  echo "make-base-image: debootstrap --variant=minbase bookworm from $mirror"
  debootstrap --variant=minbase bookworm "$root" "$mirror" >"$root.log" 2>&1 ||
    { tail -20 "$root.log" >&2; rm -rf "$root" "$root.log"; return 1; }
  rm -f "$root.log" "$root/etc/apt/sources.list" "$root/etc/resolv.conf" "$root/etc/hostname"
  rm -rf "$root"/var/cache/apt/archives/*.deb "$root"/var/lib/apt/lists/* "$root"/var/log/bootstrap.log
  {
    printf 'Types: deb\nURIs: %s\nSuites: bookworm%s\nComponents: main\n' "$mirror" "${updates:+ bookworm-updates}"
    printf 'Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg\n'
    [ -n "$security" ] && printf '\nTypes: deb\nURIs: %s\nSuites: bookworm-security\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' "$security"
  } >"$root/etc/apt/sources.list.d/debian.sources"
  tar --numeric-owner -C "$root" -cf "$1.tmp" . && mv "$1.tmp" "$1"
  rm -rf "$root"
}

# Imported again, the same files would be a new image and void every layer built on it.
if "${podman[@]}" image exists "$tag"; then
  echo "make-base-image: $tag is already there (podman rmi it for a fresh one)"
  exit 0
fi
tarball="${cache:-$(mktemp -d "${TMPDIR:-/tmp}/curio-base.XXXXXX")}/debian-12-minbase.tar"
if [ -n "$cache" ] && [ -s "$tarball" ]; then
  echo "make-base-image: reusing $tarball"
else
  mkdir -p "$(dirname "$tarball")"
  rootfs_tar "$tarball"
fi
"${podman[@]}" import --quiet \
  --change 'ENV PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin' \
  --change 'CMD ["bash"]' "$tarball" "$tag" >/dev/null
[ -n "$cache" ] || rm -rf "$(dirname "$tarball")"
echo "make-base-image: imported $tag"
