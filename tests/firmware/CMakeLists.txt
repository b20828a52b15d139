# SPDX-License-Identifier: Apache-2.0
# Firmware tests run on the host: the jig ELF in simavr, the RIMU application on its host board layer.
add_subdirectory(jig)
add_subdirectory(rimu)
