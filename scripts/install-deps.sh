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
# Embree is optional (only for `bench --reference embree`); install it where the archive has it.
missing=()
for p in "${PACKAGES[@]}" libembree-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all packages already installed"
  exit 0
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y --no-install-recommends "${PACKAGES[@]}"
$SUDO apt-get install -y --no-install-recommends libembree-dev ||
  echo "install-deps: libembree-dev not available; building without the Embree reference"
