#!/usr/bin/env bash
# Installs the Debian 12 packages Curio builds and tests with. Safe to re-run:
# apt-get skips what is already there. With --test, also what the browser
# tests need: Debian's Chromium (never a browser downloaded by a test tool),
# clang for the sanitizer and fuzzing builds, and Node.js with npm, unless a
# Node.js is already installed. With --container, what docker/test-image.sh
# needs to build and smoke-test the image here: podman (builds with
# --isolation=chroot), runc (podman's default crun cannot start containers on
# hosts with hybrid cgroups), debootstrap (the base image), jq, python3-yaml.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config
  libopencv-dev libeigen3-dev nlohmann-json3-dev libcli11-dev
  libboost-dev libsqlite3-dev libarchive-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  curl python3
)
test=0 container=0
for arg in "$@"; do
  case "$arg" in
    --test) test=1 ;;
    --container) container=1 ;;
    *) echo "usage: scripts/install-deps.sh [--test] [--container]" >&2; exit 2 ;;
  esac
done
if [ $test = 1 ]; then
  # clang with its sanitizer and libFuzzer runtimes (scripts/sanitize.sh), the
  # symbolizer for readable reports; jq for scripts/faults/, which drives the server's binary.
  # python3-jsonschema and python3-yaml check live responses against api/openapi.yaml;
  # python3-pytest runs the Python client's tests (api/python/), which speaks HTTP and
  # WebSocket through python3-requests and python3-websockets and is pip-installed by one
  # of them (python3-pip, python3-setuptools: offline, --no-build-isolation).
  packages+=(chromium clang libclang-rt-14-dev llvm-14 jq python3-jsonschema python3-yaml
    python3-pytest python3-requests python3-websockets python3-pip python3-setuptools)
  command -v node >/dev/null || packages+=(nodejs)
  command -v npm >/dev/null || packages+=(npm)
fi
[ $container = 1 ] && packages+=(podman runc debootstrap jq python3-yaml)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all packages present"
  exit 0
fi
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
