# SPDX-License-Identifier: GPL-3.0-or-later
# Plain C++ model code (no Qt): ONNX encoder on OpenCV dnn, OpenCV ml and Eigen classifiers, CSP,
# Riemannian decoders, evaluation protocols and metrics, the model bundle.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
add_library(neurohand_model STATIC)
add_library(neurohand::model ALIAS neurohand_model)
target_sources(neurohand_model PRIVATE
    bundle.cpp
    classifier.cpp
    classifiers/classifier_base.cpp
    classifiers/classifier_base.h
    classifiers/eigen_lda.cpp
    classifiers/eigen_logreg.cpp
    classifiers/opencv_bayes.cpp
    classifiers/opencv_boost.cpp
    classifiers/opencv_classifier.cpp
    classifiers/opencv_classifier.h
    classifiers/opencv_knn.cpp
    classifiers/opencv_logreg.cpp
    classifiers/opencv_mlp.cpp
    classifiers/opencv_svm.cpp
    classifiers/opencv_trees.cpp
    classifiers/riemann_mdm.cpp
    dataset.cpp
    decision_policy.cpp
    encoder.cpp
    evaluation.cpp
    features.cpp
    filter_bank.cpp
    filter_bank.h
    metrics.cpp
    projection.cpp
    random.h
    recentre.cpp
    riemann.cpp
    sha256.cpp
    splits.cpp
    window_decoder.cpp
    windows_io.cpp)
target_include_directories(neurohand_model
    PUBLIC "${PROJECT_SOURCE_DIR}/engine/include"
    PRIVATE "${PROJECT_SOURCE_DIR}/engine/src")
target_link_libraries(neurohand_model
    PUBLIC neurohand::engine_core neurohand::dsp neurohand::data Eigen3::Eigen
           nlohmann_json::nlohmann_json opencv_core
    PRIVATE opencv_dnn opencv_ml OpenSSL::Crypto neurohand::options neurohand::warnings)
target_compile_features(neurohand_model PUBLIC cxx_std_23)
neurohand_engine_library(neurohand_model)
