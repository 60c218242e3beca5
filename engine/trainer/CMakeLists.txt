# SPDX-License-Identifier: GPL-3.0-or-later
# The libtorch trainer (optional): supervised CAE, ONNX export through libonnx, neurohand-train.
# Added by engine/CMakeLists.txt only when NEUROHAND_WITH_TRAINER resolves to on.
add_library(neurohand_trainer STATIC)
add_library(neurohand::trainer ALIAS neurohand_trainer)
target_sources(neurohand_trainer PRIVATE
    src/cae.cpp
    src/onnx_export.cpp
    src/shallow.cpp
    src/train_command.cpp)
target_include_directories(neurohand_trainer PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(neurohand_trainer
    PUBLIC neurohand::model ${TORCH_LIBRARIES}
    PRIVATE onnx_proto neurohand::options neurohand::warnings)
target_compile_features(neurohand_trainer PUBLIC cxx_std_23)

add_executable(neurohand-train)
target_sources(neurohand-train PRIVATE train_main.cpp)
target_link_libraries(neurohand-train PRIVATE neurohand::trainer neurohand::options neurohand::warnings)
# Next to neurohand-cli, which runs it for `neurohand-cli train`.
set_target_properties(neurohand-train PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/app")
install(TARGETS neurohand-train RUNTIME DESTINATION bin COMPONENT trainer)
