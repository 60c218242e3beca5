# SPDX-License-Identifier: GPL-3.0-or-later
# OpenCV for a Debian multiarch cross-build (packaging/aarch64-linux-gnu.cmake). Debian's own
# OpenCVConfig.cmake ships in libopencv-dev, which is not Multi-Arch: same, so the arm64 one
# cannot be installed next to the amd64 one. This file declares the modules NeuroHand uses
# (core, imgproc, dnn, ml) from the co-installable libopencv-<module>-dev:<arch> packages, under
# the target names and variables of the real config.
set(_nh_cv_libdir "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}")
set(OpenCV_INCLUDE_DIRS /usr/include/opencv4)
include("${CMAKE_CURRENT_LIST_DIR}/OpenCVConfig-version.cmake")
set(OpenCV_VERSION "${PACKAGE_VERSION}")

set(_nh_cv_deps_core "")
set(_nh_cv_deps_imgproc opencv_core)
set(_nh_cv_deps_ml opencv_core)
set(_nh_cv_deps_dnn opencv_core opencv_imgproc)
set(OpenCV_LIBS "")
set(OpenCV_FOUND TRUE)
foreach(module core imgproc ml dnn)
    if(TARGET opencv_${module})
        list(APPEND OpenCV_LIBS opencv_${module})
        continue()
    endif()
    set(lib "${_nh_cv_libdir}/libopencv_${module}.so")
    if(NOT EXISTS "${lib}")
        if(module IN_LIST OpenCV_FIND_COMPONENTS)
            set(OpenCV_FOUND FALSE)
            set(OpenCV_NOT_FOUND_MESSAGE
                "${lib} is missing: apt-get install libopencv-${module}-dev:<arch>")
        endif()
        continue()
    endif()
    add_library(opencv_${module} SHARED IMPORTED)
    set_target_properties(opencv_${module} PROPERTIES
        IMPORTED_LOCATION "${lib}"
        INTERFACE_INCLUDE_DIRECTORIES "${OpenCV_INCLUDE_DIRS}"
        INTERFACE_LINK_LIBRARIES "${_nh_cv_deps_${module}}")
    list(APPEND OpenCV_LIBS opencv_${module})
endforeach()
