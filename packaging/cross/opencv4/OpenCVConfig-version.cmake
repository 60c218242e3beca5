# SPDX-License-Identifier: GPL-3.0-or-later
# Version of the arm64 OpenCV (see OpenCVConfig.cmake beside this file), read from its headers.
file(STRINGS /usr/include/opencv4/opencv2/core/version.hpp _nh_cv_lines
     REGEX "^#define CV_VERSION_(MAJOR|MINOR|REVISION) +[0-9]+")
set(PACKAGE_VERSION "")
foreach(part MAJOR MINOR REVISION)
    string(REGEX MATCH "CV_VERSION_${part} +([0-9]+)" _ "${_nh_cv_lines}")
    list(APPEND PACKAGE_VERSION ${CMAKE_MATCH_1})
endforeach()
list(JOIN PACKAGE_VERSION "." PACKAGE_VERSION)
if(PACKAGE_VERSION VERSION_LESS PACKAGE_FIND_VERSION)
    set(PACKAGE_VERSION_COMPATIBLE FALSE)
else()
    set(PACKAGE_VERSION_COMPATIBLE TRUE)
    if(PACKAGE_VERSION VERSION_EQUAL PACKAGE_FIND_VERSION)
        set(PACKAGE_VERSION_EXACT TRUE)
    endif()
endif()
