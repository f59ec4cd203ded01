#!/usr/bin/env bash
# Installs every Debian package ctopprm needs to build, test and benchmark.
# Run as root on Debian bookworm; nothing else is downloaded.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
packages=(
  build-essential cmake git pkg-config clang-format
  libompl-dev libboost-graph-dev libboost-filesystem-dev libboost-system-dev
  libboost-serialization-dev libboost-program-options-dev
  libeigen3-dev libfcl-dev libnanoflann-dev libpcg-cpp-dev
  libyaml-cpp-dev nlohmann-json3-dev libassimp-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  librsvg2-bin ompl-demos sqlite3 python3-matplotlib
  libjs-three chromium libpng-dev
  clang libclang-rt-14-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
