# SPDX-License-Identifier: Apache-2.0
add_subdirectory(math)
add_subdirectory(fusion)
add_subdirectory(motion)
add_subdirectory(metrics)
add_subdirectory(signal)
add_subdirectory(protocol)
