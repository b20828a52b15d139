# SPDX-License-Identifier: Apache-2.0
# Qt executables and the headless engine. The engine libraries use Qt Core only, so tests link them without widgets.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core)
qt_standard_project_setup()

add_subdirectory(bench)
add_subdirectory(sim)
add_subdirectory(engine)
add_subdirectory(devices)
add_subdirectory(cli)
if(RIMU_BUILD_GUI)
  add_subdirectory(gui)
endif()
