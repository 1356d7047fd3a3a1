#!/usr/bin/env bash
# Installs the Debian 12 packages EvoGrasp builds and tests with; only the missing ones.
# Run as root or through sudo. Safe to run again.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config clang-format
  clang libclang-rt-14-dev
  qtbase5-dev libqt5opengl5-dev libqt5charts5-dev libqt5svg5-dev
  libcoin-dev libsoqt520-dev
  libeigen3-dev libqhull-dev libassimp-dev libfcl-dev libosmesa6-dev
  libtinyxml2-dev nlohmann-json3-dev zlib1g-dev liburdfdom-dev libmujoco-dev libsqlite3-dev
  slurm-wlm
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present" >&2
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
