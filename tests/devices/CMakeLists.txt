# SPDX-License-Identifier: Apache-2.0
add_subdirectory(link)
add_subdirectory(sim)
add_subdirectory(profile)
add_subdirectory(session)
add_subdirectory(acquire)
