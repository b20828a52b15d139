#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Sets up a fresh Debian 12 machine, builds the release tree and launches the desktop application, which opens on the
# simulated lab (jig + RIMU) when no hardware is attached. Without a display it runs the `rimu demo` instead.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup-debian.sh
cmake --preset host-release
cmake --build --preset host-release -j "$(nproc)"
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
  echo "run: no display (DISPLAY/WAYLAND_DISPLAY unset): running the command-line demo instead of rimu-workbench" >&2
  exec ./build/host-release/bin/rimu demo "$@"
fi
exec ./build/host-release/bin/rimu-workbench "$@"
