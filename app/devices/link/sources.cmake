# SPDX-License-Identifier: Apache-2.0
# Links: the transport interface and its serial, Bluetooth and pseudo-terminal implementations; DeviceLink (worker
# thread, decoder stage, batches, states, statistics); the `rimu` port syntax.
target_sources(rimu_devices PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/Transport.hpp ${CMAKE_CURRENT_LIST_DIR}/Transport.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SerialTransport.hpp ${CMAKE_CURRENT_LIST_DIR}/SerialTransport.cpp
  ${CMAKE_CURRENT_LIST_DIR}/BluetoothTransport.hpp ${CMAKE_CURRENT_LIST_DIR}/BluetoothTransport.cpp
  ${CMAKE_CURRENT_LIST_DIR}/PseudoTerminal.hpp ${CMAKE_CURRENT_LIST_DIR}/PseudoTerminal.cpp
  ${CMAKE_CURRENT_LIST_DIR}/PortSpec.hpp ${CMAKE_CURRENT_LIST_DIR}/PortSpec.cpp
  ${CMAKE_CURRENT_LIST_DIR}/StreamDecoder.hpp ${CMAKE_CURRENT_LIST_DIR}/StreamDecoder.cpp
  ${CMAKE_CURRENT_LIST_DIR}/DeviceLink.hpp ${CMAKE_CURRENT_LIST_DIR}/DeviceLink.cpp
  ${CMAKE_CURRENT_LIST_DIR}/LinkWorker.hpp ${CMAKE_CURRENT_LIST_DIR}/LinkWorker.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ProtocolDecoders.hpp ${CMAKE_CURRENT_LIST_DIR}/ProtocolDecoders.cpp
  ${CMAKE_CURRENT_LIST_DIR}/RimuWireDecoder.hpp ${CMAKE_CURRENT_LIST_DIR}/RimuWireDecoder.cpp)
