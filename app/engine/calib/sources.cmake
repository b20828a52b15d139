# SPDX-License-Identifier: Apache-2.0
# Calibrations: magnetometer ellipsoid fit with sphere coverage, gyro bias/gain from jig speed-step runs,
# misalignment polynomials from the yaw/pitch alignment runs, jig time-synchronisation report; the stream choice and
# JSON of the mag/gyro results that `rimu calibrate` and the wizards share.
target_sources(rimu_engine PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/Statistics.hpp ${CMAKE_CURRENT_LIST_DIR}/Statistics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SphereCoverage.hpp ${CMAKE_CURRENT_LIST_DIR}/SphereCoverage.cpp
  ${CMAKE_CURRENT_LIST_DIR}/MagFit.hpp ${CMAKE_CURRENT_LIST_DIR}/MagFit.cpp
  ${CMAKE_CURRENT_LIST_DIR}/GyroFit.hpp ${CMAKE_CURRENT_LIST_DIR}/GyroFit.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Alignment.hpp ${CMAKE_CURRENT_LIST_DIR}/Alignment.cpp
  ${CMAKE_CURRENT_LIST_DIR}/TimeSync.hpp ${CMAKE_CURRENT_LIST_DIR}/TimeSync.cpp
  ${CMAKE_CURRENT_LIST_DIR}/CalibrationJson.hpp ${CMAKE_CURRENT_LIST_DIR}/CalibrationJson.cpp)
