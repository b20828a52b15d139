#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# build_jig_elf.sh SOURCE_DIR BINARY_DIR — configures the avr-atmega2560 preset into BINARY_DIR (a folder of the host
# build, so that host trees never share a cross tree), builds the jig firmware ELF there, and checks it: no heap, no
# exception runtime, no RTTI or virtual tables, and flash/RAM within budgets that leave most of the ATmega2560
# (256 KiB flash, 8 KiB SRAM) free: flash ≤ 64 KiB, static RAM ≤ 6 KiB (≥ 2 KiB for the stack).
set -euo pipefail
src=$1
bin=$2
cd "$src"
if [ ! -f "$bin/CMakeCache.txt" ]; then
  cmake --preset avr-atmega2560 -B "$bin" >/dev/null
fi
cmake --build "$bin" --target rimu-jig-firmware
elf="$bin/bin/rimu-jig-firmware.elf"
test -f "$elf"
forbidden='^(malloc|free|calloc|realloc|_Zn[wa][jm].*|_Zd[la]Pv.*|__cxa_.*|__gxx_personality_v0|_Unwind_.*|_ZTV.*|_ZTI.*|__dynamic_cast)$'
bad=$(avr-nm "$elf" | awk '{print $NF}' | grep -E "$forbidden" || true)
if [ -n "$bad" ]; then
  echo "build_jig_elf: $elf contains forbidden symbols:" $bad >&2
  exit 1
fi
avr-size --format=avr --mcu=atmega2560 "$elf"
read -r text data bss _ < <(avr-size --format=berkeley "$elf" | awk 'NR==2{print $1, $2, $3}')
flash=$((text + data))
ram=$((data + bss))
echo "jig firmware: flash $flash B of 262144 (budget 65536), static RAM $ram B of 8192 (budget 6144)"
if [ "$flash" -gt 65536 ] || [ "$ram" -gt 6144 ]; then
  echo "build_jig_elf: over budget" >&2
  exit 1
fi
