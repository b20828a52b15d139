# SPDX-License-Identifier: Apache-2.0
# Motion profiles: model and validation, JSON files, JavaScript front end, templates, preview.
target_sources(rimu_devices PRIVATE
               ${CMAKE_CURRENT_LIST_DIR}/MotionProfile.hpp ${CMAKE_CURRENT_LIST_DIR}/MotionProfile.cpp
               ${CMAKE_CURRENT_LIST_DIR}/ProfileJson.hpp ${CMAKE_CURRENT_LIST_DIR}/ProfileJson.cpp
               ${CMAKE_CURRENT_LIST_DIR}/ProfileScript.hpp ${CMAKE_CURRENT_LIST_DIR}/ProfileScript.cpp
               ${CMAKE_CURRENT_LIST_DIR}/ProfileTemplates.hpp ${CMAKE_CURRENT_LIST_DIR}/ProfileTemplates.cpp
               ${CMAKE_CURRENT_LIST_DIR}/ProfilePreview.hpp ${CMAKE_CURRENT_LIST_DIR}/ProfilePreview.cpp)
