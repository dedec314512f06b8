#!/usr/bin/env bash
# Builds docker/Dockerfile with podman and smoke-tests the image, here, with no
# registry and no container runtime (docs/container.md says what that leaves
# out). Steps, each timed:
#  1. base: docker.io/library/debian:12 made by docker/make-base-image.sh;
#  2. build: `podman build --isolation=chroot --pull=never --format docker`
#     (the Docker format keeps HEALTHCHECK), as a user's `docker build` would;
#  3. smoke: the image run, by `podman run` where it can start a container
#     here, else mounted and its entrypoint run under chroot as its user
#     (docker/image-lib.sh; --runner picks one), then its configuration, libraries, user, token,
#     Host check, HEALTHCHECK, an upload, a short session and its results, and
#     a restart on the same volume are checked (PASS/FAIL per check);
#  4. with --demo, the image built again with CURIO_DEMO=1 and its demo maps checked.
# Exits 1 on any FAIL. Needs root and scripts/install-deps.sh --container.
#
#   docker/test-image.sh [--demo] [--runner auto|podman|chroot]
#
# Its podman storage is a folder of its own, removed at exit with every image
# and mount it made; CURIO_IMAGE_STORAGE=DIR keeps one across runs instead
# (layers cached: a rerun rebuilds what changed). The base's root file system is
# cached in var/cache/container/ (delete it for a fresh debootstrap).
# CURIO_IMAGE_NICE (default 10) is the build's niceness.
set -uo pipefail
cd "$(dirname "$0")/.."
CURIO_SOURCE="$PWD"
demo=0 runner=auto
usage() { echo "usage: docker/test-image.sh [--demo] [--runner auto|podman|chroot]" >&2; exit 2; }
while [ $# -gt 0 ]; do
  case "$1" in
    --demo) demo=1 ;;
    --runner) runner="${2:-}"; shift; [[ "$runner" =~ ^(auto|podman|chroot)$ ]] || usage ;;
    *) usage ;;
  esac
  shift
done
source scripts/faults/lib.sh
source docker/image-lib.sh
[ "$(id -u)" -eq 0 ] || die "needs root (debootstrap, podman's storage, mounts, chroot)"
for tool in podman runc debootstrap jq curl python3 chroot; do
  command -v "$tool" >/dev/null || die "$tool is needed: scripts/install-deps.sh --container"
done

FAULTS_WORK="$(mktemp -d /tmp/curio-image-test.XXXXXX)"
FAULTS_STARTS=0
storage="${CURIO_IMAGE_STORAGE:-$FAULTS_WORK/storage}"
PODMAN_CMD=(podman --root "$storage" --runroot "$storage.run" --storage-driver overlay)
TEST_IMAGE=localhost/curio:image-test
IMAGES_MADE=("$TEST_IMAGE")
cleanup() {
  local pid
  for pid in "${FAULTS_PIDS[@]}"; do own_kill KILL "$pid"; wait "$pid" 2>/dev/null; done
  close_image
  if [ -z "${CURIO_IMAGE_STORAGE:-}" ]; then
    "${PODMAN_CMD[@]}" rm -af >/dev/null 2>&1
    "${PODMAN_CMD[@]}" rmi -af >/dev/null 2>&1
  else
    "${PODMAN_CMD[@]}" rmi -f "${IMAGES_MADE[@]}" >/dev/null 2>&1
  fi
  # podman leaves its storage's own overlay mounts: none may outlive the run.
  findmnt -rn -o TARGET | grep -F "$FAULTS_WORK/" | sort -r | while read -r m; do umount -l "$m"; done
  rm -rf "$FAULTS_WORK"
}
trap cleanup EXIT
timings=()
timed() {  # timed NAME COMMAND...: runs it, records its duration
  local name="$1" t0=$SECONDS status; shift
  "$@"; status=$?
  timings+=("$name $((SECONDS - t0)) s")
  return $status
}
started=$SECONDS

echo "== base"
step_base() {
  PODMAN="${PODMAN_CMD[*]}" docker/make-base-image.sh --cache var/cache/container
}
timed base step_base || die "no base image"

echo "== build"
build_image() {  # build_image TAG [BUILD-ARGS...]
  local tag="$1"; shift
  nice -n "${CURIO_IMAGE_NICE:-10}" "${PODMAN_CMD[@]}" build --isolation=chroot --pull=never --format docker \
    -f docker/Dockerfile -t "$tag" "$@" . >"$FAULTS_WORK/build-$(basename "$tag").log" 2>&1 ||
    { tail -40 "$FAULTS_WORK/build-$(basename "$tag").log"; return 1; }
}
timed build build_image "$TEST_IMAGE" || die "podman build failed"
note "image $TEST_IMAGE: $(image_field "$TEST_IMAGE" '{{.Size}}' | awk '{ printf "%.0f MB", $1 / 1e6 }')"

source docker/image-checks.sh
case "$runner" in
  auto) if podman_can_run "$TEST_IMAGE"; then IMAGE_RUNNER=podman; else IMAGE_RUNNER=chroot; fi ;;
  *) IMAGE_RUNNER="$runner" ;;
esac
echo "== smoke ($IMAGE_RUNNER)"
timed smoke smoke_image "$TEST_IMAGE"

if [ $demo = 1 ]; then
  echo "== demo"
  IMAGES_MADE+=(localhost/curio:image-test-demo)
  timed demo-build build_image localhost/curio:image-test-demo --build-arg CURIO_DEMO=1 || die "podman build with CURIO_DEMO=1 failed"
  timed demo-smoke smoke_demo localhost/curio:image-test-demo
fi

echo "durations: ${timings[*]}; total $((SECONDS - started)) s"
echo "$FAULTS_PASSED passed, $FAULTS_FAILED failed"
[ "$FAULTS_FAILED" -eq 0 ]
