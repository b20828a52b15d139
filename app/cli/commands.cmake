# SPDX-License-Identifier: Apache-2.0
target_sources(rimu PRIVATE BenchCommand.cpp CalibrateCommand.cpp AlignCommand.cpp)
target_sources(rimu PRIVATE ReportCommand.cpp)
target_link_libraries(rimu PRIVATE rimu::report)
target_sources(rimu PRIVATE AnalyzeCommand.cpp)
# Device sub-commands (issue 4), one file each.
target_sources(rimu PRIVATE JigProfileCommand.cpp)
target_sources(rimu PRIVATE SimCommand.cpp)
target_sources(rimu PRIVATE AcquireCommand.cpp)
target_link_libraries(rimu PRIVATE rimu::devices)
