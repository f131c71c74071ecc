#!/usr/bin/env bash
# Installs the Debian 12 packages trench_finder needs, when they are missing.
# Usage: scripts/install_deps.sh [core|all]   (default: all but ROS)
set -euo pipefail

set_name=${1:-all}
pkgs=(build-essential cmake libeigen3-dev)
if [ "$set_name" != core ]; then
  pkgs+=(libyaml-cpp-dev libgtest-dev libbenchmark-dev libopencv-core-dev libopencv-imgproc-dev
    libopencv-imgcodecs-dev)
fi

missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install_deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null 2>&1 || { echo "install_deps: need root or sudo to install ${missing[*]}" >&2; exit 1; }
  SUDO=sudo
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
