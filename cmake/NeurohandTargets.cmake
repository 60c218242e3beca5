# SPDX-License-Identifier: GPL-3.0-or-later
# Interface targets every NeuroHand target links privately: language level, Qt hygiene, warnings.

add_library(neurohand_options INTERFACE)
add_library(neurohand::options ALIAS neurohand_options)
target_compile_features(neurohand_options INTERFACE cxx_std_23)
target_compile_definitions(neurohand_options INTERFACE
    QT_NO_CAST_FROM_ASCII
    QT_NO_CONTEXTLESS_CONNECT
    QT_NO_NARROWING_CONVERSIONS_IN_CONNECT
    $<$<CONFIG:Debug>:NEUROHAND_DEBUG>)
if(NEUROHAND_ENABLE_ASAN)
    target_compile_options(neurohand_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(neurohand_options INTERFACE -fsanitize=address,undefined)
endif()

if(NEUROHAND_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "NEUROHAND_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-16)")
    endif()
    # libstdc++ 12 only declares std::expected when __cpp_concepts >= 202002L; clang 16 implements
    # what <expected> needs but still reports 201907L. The fuzz build alone raises the macro.
    target_compile_options(neurohand_options INTERFACE
        -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
        -D__cpp_concepts=202002L -Wno-macro-redefined)
    target_link_options(neurohand_options INTERFACE -fsanitize=address,undefined)
endif()

add_library(neurohand_warnings INTERFACE)
add_library(neurohand::warnings ALIAS neurohand_warnings)
target_compile_options(neurohand_warnings INTERFACE
    -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
    -Woverloaded-virtual -Wnull-dereference -Wimplicit-fallthrough
    $<$<BOOL:${NEUROHAND_WARNINGS_AS_ERRORS}>:-Werror>)

# Fails the configure step when the engine (or anything it links) pulls in QtGui or QtWidgets:
# the engine must stay usable and testable without a display (shared/STYLE.md section 1).
function(_neurohand_collect_links target out_var)
    set(seen ${${out_var}})
    if(NOT TARGET ${target})
        return()
    endif()
    get_target_property(aliased ${target} ALIASED_TARGET)
    if(aliased)
        set(target ${aliased})
    endif()
    if(target IN_LIST seen)
        return()
    endif()
    list(APPEND seen ${target})
    get_target_property(type ${target} TYPE)
    set(links "")
    get_target_property(iface ${target} INTERFACE_LINK_LIBRARIES)
    if(iface)
        list(APPEND links ${iface})
    endif()
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
        get_target_property(direct ${target} LINK_LIBRARIES)
        if(direct)
            list(APPEND links ${direct})
        endif()
    endif()
    foreach(dep IN LISTS links)
        string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" dep "${dep}")
        if(dep MATCHES "^\\$<")
            continue()
        endif()
        _neurohand_collect_links(${dep} seen)
    endforeach()
    set(${out_var} ${seen} PARENT_SCOPE)
endfunction()

function(neurohand_check_engine_is_headless)
    get_property(engine_targets GLOBAL PROPERTY NEUROHAND_ENGINE_TARGETS)
    foreach(t IN LISTS engine_targets)
        set(all "")
        _neurohand_collect_links(${t} all)
        foreach(forbidden Qt6::Gui Qt6::Widgets Qt::Gui Qt::Widgets)
            if(TARGET ${forbidden})
                get_target_property(real ${forbidden} ALIASED_TARGET)
                if(NOT real)
                    set(real ${forbidden})
                endif()
                if(real IN_LIST all OR forbidden IN_LIST all)
                    message(FATAL_ERROR "${t} links ${forbidden}: the engine must not depend on QtGui "
                                        "or QtWidgets (shared/STYLE.md section 1)")
                endif()
            endif()
        endforeach()
    endforeach()
endfunction()

# Registers an engine (sub-)library for the headless check above.
function(neurohand_engine_library target)
    set_property(GLOBAL APPEND PROPERTY NEUROHAND_ENGINE_TARGETS ${target})
endfunction()
