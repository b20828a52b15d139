# SPDX-License-Identifier: Apache-2.0
add_executable(rimu main.cpp Command.hpp CliSupport.cpp CliSupport.hpp Interrupt.cpp Interrupt.hpp DemoCommand.cpp ExportCommand.cpp
               OptimizeCommand.cpp)
# Sub-commands of the engine, one list per owner.
include(${CMAKE_CURRENT_SOURCE_DIR}/commands.cmake)
rimu_project_target(rimu)
target_compile_features(rimu PRIVATE cxx_std_17)
target_compile_definitions(rimu PRIVATE RIMU_VERSION="${PROJECT_VERSION}")
target_include_directories(rimu PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rimu PRIVATE rimu::engine rimu::bench rimu::sim rimu::core Qt6::Core)
