#!/usr/bin/env bash
# Installs the Debian packages the build needs; as non-root, prints the exact command and fails.
set -euo pipefail
packages=(
  cmake g++ make pkg-config
  libglpk-dev libeigen3-dev nlohmann-json3-dev libcli11-dev libgtest-dev
  clang libclang-rt-14-dev
  libbox2d-dev
  xvfb xauth
  parallel
  slurm-wlm munge
  libimgui-dev libglfw3-dev libosmesa6-dev libstb-dev libgif-dev
)
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0
if [ "$(id -u)" -eq 0 ]; then
  echo "installing missing packages: ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q >&2
  apt-get install -y -q "${missing[@]}" >&2
else
  echo "missing packages; run:" >&2
  echo "  sudo apt-get install -y ${missing[*]}" >&2
  exit 1
fi
