# SPDX-License-Identifier: Apache-2.0
# libFuzzer targets of the wire-protocol decoders (core/protocol): the jig device parser, the jig reply decoder, the
# RIMU legacy stream decoder and the framed decoder. The protocol sources are compiled into each target, so that
# they carry the fuzzer's coverage instrumentation (the core library of this tree does not); the rest of the core
# comes from rimu::core. Each target has a ctest entry, label fuzz, that runs it for 5 s from its committed corpus
# (tests/fuzz/corpus/<name>, written by ProtocolFuzzCorpus); new inputs go to the build tree, never into it.
set(_protocol_fuzz_sources
  ${PROJECT_SOURCE_DIR}/core/src/protocol/Crc16.cpp
  ${PROJECT_SOURCE_DIR}/core/src/protocol/JigProtocol.cpp
  ${PROJECT_SOURCE_DIR}/core/src/protocol/RimuLegacy.cpp
  ${PROJECT_SOURCE_DIR}/core/src/protocol/FramedProtocol.cpp)

foreach(_pair IN ITEMS "JigDeviceParserFuzz;jig_device" "JigReplyDecoderFuzz;jig_reply" "RimuLegacyFuzz;rimu_legacy"
                       "FramedDecoderFuzz;framed")
  list(GET _pair 0 _fuzz)
  list(GET _pair 1 _corpus)
  add_executable(${_fuzz} ${_fuzz}.cpp ${_protocol_fuzz_sources})
  rimu_project_target(${_fuzz})
  target_link_libraries(${_fuzz} PRIVATE rimu::core)
  target_compile_options(${_fuzz} PRIVATE ${_rimu_fuzz_flags})
  target_link_options(${_fuzz} PRIVATE ${_rimu_fuzz_flags})
  add_dependencies(fuzzers ${_fuzz})

  set(_work "${CMAKE_CURRENT_BINARY_DIR}/corpus-work/${_corpus}")
  file(MAKE_DIRECTORY "${_work}")
  add_test(NAME ${_fuzz}
    COMMAND ${_fuzz} -max_total_time=5 -timeout=5 -rss_limit_mb=2048 -print_final_stats=1
            -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/ "${_work}" "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_corpus}")
  set_tests_properties(${_fuzz} PROPERTIES LABELS fuzz TIMEOUT 120)
endforeach()

# The seed corpus generator (our encoders only; the committed corpora were written by it).
add_executable(ProtocolFuzzCorpus ProtocolFuzzCorpus.cpp)
rimu_project_target(ProtocolFuzzCorpus)
target_link_libraries(ProtocolFuzzCorpus PRIVATE rimu::core)
