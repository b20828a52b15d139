#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs every Debian 12 package the project builds, tests and runs with (idempotent; uses sudo when not root).
# Why each one is needed: README.md, "Dependencies".
set -euo pipefail

packages=(
  # toolchain and test tools
  build-essential cmake ninja-build pkg-config git python3 clang libclang-rt-14-dev clang-format clang-tidy
  libgtest-dev libgmock-dev libbenchmark-dev
  # numerics and file formats
  libeigen3-dev libmatio-dev libsqlite3-dev libnlopt-cxx-dev
  # cross toolchains and the AVR simulator for the firmware
  gcc-avr avr-libc binutils-avr simavr libsimavr-dev
  gcc-arm-none-eabi libnewlib-arm-none-eabi binutils-arm-none-eabi
  # Qt 6.4 and plotting
  qt6-base-dev qt6-serialport-dev qt6-connectivity-dev qt6-charts-dev qt6-3d-dev qt6-declarative-dev
  qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools libqcustomplot-dev libgl-dev
  # headless GUI tests
  xvfb xauth libgl1-mesa-dri
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} Debian packages are installed"
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
  SUDO=()
else
  command -v sudo >/dev/null || { echo "setup: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  SUDO=(sudo)
fi
echo "setup: installing ${#missing[@]} packages: ${missing[*]}"
"${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q
"${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
