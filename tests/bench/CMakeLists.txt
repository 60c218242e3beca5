# SPDX-License-Identifier: GPL-3.0-or-later
# Google Benchmark programs (not part of ctest: they print medians, they do not pass or fail).
# Run: cmake --build <dir> --target benchmarks && <dir>/tests/bench/<program>
add_custom_target(benchmarks)

add_executable(exo_bench exo_bench.cpp)
target_link_libraries(exo_bench PRIVATE neurohand::exo_host neurohand::exo_pty_device
                      benchmark::benchmark neurohand::options neurohand::warnings)
add_dependencies(benchmarks exo_bench)

add_executable(model_bench model_bench.cpp)
target_link_libraries(model_bench PRIVATE neurohand::model opencv_core
                      benchmark::benchmark neurohand::options neurohand::warnings)
target_compile_definitions(model_bench PRIVATE
    NEUROHAND_CAE_MODEL_DIR="${PROJECT_SOURCE_DIR}/resources/models/cae")
add_dependencies(benchmarks model_bench)

add_executable(epoc_decode_bench epoc_decode_bench.cpp)
target_link_libraries(epoc_decode_bench PRIVATE neurohand::emotiv
                      benchmark::benchmark neurohand::options neurohand::warnings)
add_dependencies(benchmarks epoc_decode_bench)

add_executable(dsp_bench dsp_bench.cpp)
target_link_libraries(dsp_bench PRIVATE neurohand::dsp
                      benchmark::benchmark neurohand::options neurohand::warnings)
add_dependencies(benchmarks dsp_bench)

add_executable(db_bench db_bench.cpp)
target_link_libraries(db_bench PRIVATE neurohand::db
                      benchmark::benchmark neurohand::options neurohand::warnings)
add_dependencies(benchmarks db_bench)
