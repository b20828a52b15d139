#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Sets up a fresh Debian 12 machine, builds everything and runs every test except the `slow` label.
# The `target` tests cross-build the core for the ATmega2560 and both Cortex-M presets and check the archives.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup-debian.sh
./scripts/lint.sh  # clang-format check: the committed style is part of the build
preset=${RIMU_TEST_PRESET:-host-debug}
cmake --preset "$preset"
cmake --build --preset "$preset" -j "$(nproc)"
ctest --preset "$preset" "$@"
# The libFuzzer targets need clang: a short run of each from its committed corpus (label fuzz).
if [ $# -eq 0 ]; then
  cmake --preset host-fuzz >/dev/null
  cmake --build --preset host-fuzz --target fuzzers -j "$(nproc)"
  ctest --test-dir build/host-fuzz -L fuzz --output-on-failure
fi
