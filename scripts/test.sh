#!/usr/bin/env bash
# One command on a fresh Debian/Ubuntu machine: install packages, build in Release, run every test.
# Tests that need ../shared/scenes skip with a message when it is absent.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
ctest --test-dir build --output-on-failure -j "${JOBS:-$(nproc)}" --timeout 900
