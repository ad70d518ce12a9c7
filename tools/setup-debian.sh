#!/usr/bin/env bash
# Installs the Debian 12 packages libdacvox's build, tests, tools and examples use.
# Idempotent: does nothing when everything is already installed. Needs root (or sudo).
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config clang libclang-rt-14-dev libfuzzer-14-dev
  libpng-dev libsdsl-dev
  libosmesa6-dev libegl1-mesa-dev libgles-dev libgl-dev libepoxy-dev glslang-tools
  mesa-vulkan-drivers libvulkan-dev
  libglfw3-dev libglm-dev xvfb xauth
  pybind11-dev python3-dev python3-venv
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
    echo "setup-debian: need root to install: ${missing[*]}" >&2; exit 1
  fi
fi
echo "setup-debian: installing ${missing[*]}" >&2
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
