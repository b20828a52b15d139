# SPDX-License-Identifier: Apache-2.0
# Optimisation: grid, the dissertation's GA, NLopt; the default grid parameters, search boxes and jig cost that
# `rimu optimize` and the optimisation wizard share. Debian ships two NLopt configs (C and C++ libraries) under the
# same package name; we use the C API, which both provide.
find_package(NLopt REQUIRED)
find_package(Threads REQUIRED)
target_sources(rimu_engine PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/Optimization.hpp ${CMAKE_CURRENT_LIST_DIR}/Optimization.cpp
  ${CMAKE_CURRENT_LIST_DIR}/GridSearch.hpp ${CMAKE_CURRENT_LIST_DIR}/GridSearch.cpp
  ${CMAKE_CURRENT_LIST_DIR}/GeneticAlgorithm.hpp ${CMAKE_CURRENT_LIST_DIR}/GeneticAlgorithm.cpp
  ${CMAKE_CURRENT_LIST_DIR}/NloptMinimize.hpp ${CMAKE_CURRENT_LIST_DIR}/NloptMinimize.cpp
  ${CMAKE_CURRENT_LIST_DIR}/OptimizationDefaults.hpp ${CMAKE_CURRENT_LIST_DIR}/OptimizationDefaults.cpp
  ${CMAKE_CURRENT_LIST_DIR}/detail/OptCommon.hpp ${CMAKE_CURRENT_LIST_DIR}/detail/UniformRandom.hpp
  ${CMAKE_CURRENT_LIST_DIR}/detail/GaOperators.hpp
  ${CMAKE_CURRENT_LIST_DIR}/detail/ParallelEvaluator.hpp ${CMAKE_CURRENT_LIST_DIR}/detail/ParallelEvaluator.cpp)
target_link_libraries(rimu_engine PRIVATE NLopt::nlopt Threads::Threads)
