#!/usr/bin/env bash
# Installs the Debian packages shadowplay needs, only those that are missing.
# Run as root on Debian 12 (CI and the README's quick start do).
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libompl-dev libfcl-dev libcgal-dev libosmesa6-dev libegl-dev libgles-dev libgl-dev
  libopencv-dev libopencv-contrib-dev libassimp-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libssl-dev
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev libboost-dev libpng-dev libjpeg-dev libdeflate-dev libisal-dev
  gstreamer1.0-plugins-base gstreamer1.0-plugins-good gstreamer1.0-plugins-ugly
  gstreamer1.0-libav libgstreamer1.0-dev libgstreamer-plugins-base1.0-dev
  libcpp-httplib-dev libsndfile1-dev libsamplerate0-dev libpango1.0-dev libcairo2-dev fonts-noto-cjk
  libgtest-dev googletest libbenchmark-dev ffmpeg clang libclang-rt-14-dev python3 chromium
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} Debian packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "setup: not root; run as root: apt-get install ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
