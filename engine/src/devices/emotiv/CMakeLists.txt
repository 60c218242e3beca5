# SPDX-License-Identifier: GPL-3.0-or-later
# Emotiv EPOC/EPOC+/EPOC X acquisition: the "cortex" source (QtWebSockets, TLS) and the
# "epoc-hid" source (hidapi + OpenSSL libcrypto AES-128-ECB). QtCore/QtNetwork/QtWebSockets only.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Network WebSockets)
pkg_check_modules(HIDAPI REQUIRED IMPORTED_TARGET hidapi-hidraw)

add_library(neurohand_emotiv STATIC)
add_library(neurohand::emotiv ALIAS neurohand_emotiv)
set_target_properties(neurohand_emotiv PROPERTIES AUTOMOC ON)
target_sources(neurohand_emotiv PRIVATE
    cortex_protocol.cpp
    cortex_source.cpp
    cortex_worker.cpp
    cortex_worker.h
    emotiv_sources.cpp
    epoc_hid_source.cpp
    epoc_protocol.cpp)
target_include_directories(neurohand_emotiv
    PUBLIC "${PROJECT_SOURCE_DIR}/engine/include"
    PRIVATE "${PROJECT_SOURCE_DIR}/engine/src")
target_link_libraries(neurohand_emotiv
    PUBLIC neurohand::engine_core Qt6::Core
    PRIVATE Qt6::Network Qt6::WebSockets OpenSSL::Crypto PkgConfig::HIDAPI
            neurohand::options neurohand::warnings)
target_compile_features(neurohand_emotiv PUBLIC cxx_std_23)
neurohand_engine_library(neurohand_emotiv)
