#!/usr/bin/env bash
# Configures and builds accelscope in Release into build/ (executable: build/bin/accelscope).
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${JOBS:-$(nproc)}
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build build -j "$JOBS"
