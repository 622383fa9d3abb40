#!/usr/bin/env bash
# Installs the Debian packages that building and testing Genu need, and only those missing.
# Usage: packaging/install-deps.sh        (as root, or as a user with sudo)
set -euo pipefail

packages=(
  # toolchain
  g++ cmake ninja-build ccache pkg-config make git clang-format
  # core
  libeigen3-dev
  # hardware
  libspdlog-dev libcomedi-dev
  # database
  qt6-base-dev libqt6sql6-sqlite libqt6sql6-psql libsodium-dev sqlite3 postgresql
  # ui
  qt6-charts-dev libqt6opengl6-dev libxkbcommon-dev qt6-svg-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools libgl-dev xvfb xauth
  # tests and benchmarks (make bench-check runs tests/bench/bench_check.py)
  libgtest-dev libgmock-dev libbenchmark-dev python3
  # packaging (make package, the package test)
  lintian librsvg2-bin appstream desktop-file-utils
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${#missing[@]} missing packages: ${missing[*]}"
if [ "$(id -u)" -eq 0 ]; then
  sudo_cmd=()
elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
  sudo_cmd=(sudo -n)
else
  echo "install-deps: cannot install ${missing[*]}: run as root, or as a user with passwordless sudo," >&2
  echo "install-deps: e.g. 'sudo packaging/install-deps.sh', then run make again." >&2
  exit 1
fi

export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
