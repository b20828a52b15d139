# SPDX-License-Identifier: Apache-2.0
# The evaluation pipeline (dissertation and default profiles). The lab MATLAB importer lives in io/ with the other
# formats but is maintained with the evaluation, so it is listed here rather than in io/sources.cmake.
target_sources(rimu_engine PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/../io/LabMatImporter.cpp
  ${CMAKE_CURRENT_LIST_DIR}/JigPipeline.hpp
  ${CMAKE_CURRENT_LIST_DIR}/JigPipeline.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ScenarioInputs.hpp
  ${CMAKE_CURRENT_LIST_DIR}/ScenarioInputs.cpp
  ${CMAKE_CURRENT_LIST_DIR}/JigEvaluation.hpp
  ${CMAKE_CURRENT_LIST_DIR}/JigEvaluation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/StaticAnalyses.hpp
  ${CMAKE_CURRENT_LIST_DIR}/StaticAnalyses.cpp)
