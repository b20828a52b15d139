# SPDX-License-Identifier: Apache-2.0
target_sources(rimu_devices PRIVATE ${CMAKE_CURRENT_LIST_DIR}/SessionWriter.hpp ${CMAKE_CURRENT_LIST_DIR}/SessionWriter.cpp)
