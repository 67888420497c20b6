#!/usr/bin/env bash
# One command on a fresh Debian/Ubuntu machine: install packages, build in Release, launch
# accelscope on the bundled default scene. Extra arguments are passed to accelscope.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
exec build/bin/accelscope "$@"
