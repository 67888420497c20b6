#!/usr/bin/env bash
# Installs the Debian/Ubuntu packages accelscope needs (uses sudo when not root).
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
PACKAGES=(cmake g++ pkg-config make
  libimgui-dev libglfw3-dev libglm-dev libtinygltf-dev libopenmesh-dev libstb-dev
  libepoxy-dev libegl-dev libgl-dev libgl1-mesa-dri libegl-mesa0
  xvfb xauth mesa-utils
  libgtest-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev libtbb-dev)
# Optional: Embree (only for `bench --reference embree`), xdotool (the real X input test,
# tests/app/test_cli_view_x_input.cpp) and giflib (`view --export OUT.gif`; without it the export
# writes PNGs only); installed where the archive has them, and a missing one never fails the script.
OPTIONAL=(libembree-dev xdotool libgif-dev)
installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }
missing=()
for p in "${PACKAGES[@]}"; do installed "$p" || missing+=("$p"); done
missing_optional=()
for p in "${OPTIONAL[@]}"; do installed "$p" || missing_optional+=("$p"); done
if [ ${#missing[@]} -eq 0 ] && [ ${#missing_optional[@]} -eq 0 ]; then
  echo "install-deps: all packages already installed"
  exit 0
fi
export DEBIAN_FRONTEND=noninteractive
if [ ${#missing[@]} -gt 0 ]; then
  $SUDO apt-get update -qq
  $SUDO apt-get install -y --no-install-recommends "${PACKAGES[@]}"
else
  $SUDO apt-get update -qq || echo "install-deps: apt-get update failed"
fi
for p in "${missing_optional[@]}"; do
  $SUDO apt-get install -y --no-install-recommends "$p" ||
    echo "install-deps: $p not available; going on without it (optional)"
done
