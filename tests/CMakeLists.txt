# SPDX-License-Identifier: Apache-2.0
set(RIMU_SHARED_DATASETS "${PROJECT_SOURCE_DIR}/../shared/datasets" CACHE PATH
    "Folder of the lab's real recordings; tests that need it skip when it is absent")

add_subdirectory(support)
add_subdirectory(core)
add_subdirectory(target)
if(RIMU_BUILD_APP)
  add_subdirectory(app)
  add_subdirectory(engine)
  add_subdirectory(devices)
  add_subdirectory(widgets)
  add_subdirectory(gui)
endif()
add_subdirectory(firmware)
if(RIMU_ENABLE_FUZZ)
  add_subdirectory(fuzz)
endif()
