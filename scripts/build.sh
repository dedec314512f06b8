#!/usr/bin/env bash
# Configures and builds Curio (Release) into build/. Arguments go to CMake's
# configure step (docker/Dockerfile: -DCURIO_BUILD_TESTS=OFF -DCURIO_BUILD_BENCH=OFF);
# CMake keeps them in build/CMakeCache.txt for later runs.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build build --parallel "$(nproc)"
