# SPDX-License-Identifier: Apache-2.0
# Firmware of both boards on the shared core. firmware/jig: the ATmega2560 jig firmware (built by the avr preset; the
# host only builds its simavr test harness under tests/). firmware/rimu: the RIMU application, its SAMC21 board layer
# (Cortex-M0+ preset) and a host board layer whose sensors are simulated.
add_subdirectory(jig)
add_subdirectory(rimu)
