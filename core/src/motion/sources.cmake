# SPDX-License-Identifier: Apache-2.0
target_sources(rimu_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/JigCommand.cpp
  ${CMAKE_CURRENT_LIST_DIR}/JigPlanner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/StepSchedule.cpp
  ${CMAKE_CURRENT_LIST_DIR}/CompactStepScheduler.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ReferenceKinematics.cpp)
