#!/usr/bin/env bash
# Installs every Debian package ccsim needs (build, run, test). Idempotent: does nothing,
# in well under a second, when everything is already there. The one list of packages.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libbullet-dev libbullet-extras-dev
  libeigen3-dev
  libosmesa6-dev
  libassimp-dev
  libimgui-dev libstb-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  libyaml-cpp-dev libpng-dev zlib1g-dev libhdf5-dev liburdfdom-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  ffmpeg fonts-dejavu-core python3 time
  qpdf poppler-utils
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

echo "install-deps: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
