#!/usr/bin/env bash
# Installs, with apt-get, the Debian bookworm packages mpm builds and tests with.
# Idempotent: when every package is already there it does nothing (and needs no network).
set -euo pipefail

packages=(
  cmake make g++ ccache pkg-config
  libompl-dev ompl-demos
  libmujoco-dev libqhull-dev libgl-dev
  libeigen3-dev
  libboost-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libgtest-dev googletest
  nlohmann-json3-dev
  libpng-dev libgif-dev libegl-dev libegl-mesa0 libgl1-mesa-dri
  python3 python3-matplotlib
  pybind11-dev python3-dev python3-numpy python3-pytest
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [ "$status" = "installed" ] || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
