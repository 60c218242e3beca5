# SPDX-License-Identifier: GPL-3.0-or-later
# Every third-party package NeuroHand uses, found once here (installed by packaging/setup-deps.sh).

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4.5 REQUIRED COMPONENTS core imgproc dnn ml)
find_package(PkgConfig REQUIRED)

set(_qt_components Core Sql SerialPort WebSockets Test)
if(NEUROHAND_BUILD_GUI)
    list(APPEND _qt_components Gui Widgets Svg PrintSupport LinguistTools)
endif()
find_package(Qt6 6.4 REQUIRED COMPONENTS ${_qt_components})
qt_standard_project_setup()

if(NEUROHAND_BUILD_GUI)
    find_package(QCustomPlotQt6 REQUIRED)
endif()

if(NEUROHAND_BUILD_TESTS)
    find_package(GTest REQUIRED)
    include(GoogleTest)
endif()
if(NEUROHAND_BUILD_BENCHMARKS)
    find_package(benchmark REQUIRED)
endif()
