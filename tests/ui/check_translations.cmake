# SPDX-License-Identifier: GPL-3.0-or-later
# Fails when lupdate, run on the program's sources, would add or change a text of the German or
# Arabic catalogue (translations/neurohand_de.ts, _ar.ts) or leaves one unfinished: such a text
# shows in English on a German or Arabic station. Works on copies; the tree is not touched.
#   cmake -DLUPDATE=... -DSOURCES=<list file> -DTS_DIR=... -DINCLUDES="a|b" -DWORK=... -P ...
string(REPLACE "|" ";" _includes "${INCLUDES}")
set(_include_args)
foreach(_dir IN LISTS _includes)
    list(APPEND _include_args "-I${_dir}")
endforeach()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(_problems "")
foreach(_language de ar)
    set(_ts "${WORK}/neurohand_${_language}.ts")
    file(COPY_FILE "${TS_DIR}/neurohand_${_language}.ts" "${_ts}")
    execute_process(COMMAND "${LUPDATE}" -no-obsolete -locations none ${_include_args}
                            "@${SOURCES}" -ts "${_ts}"
                    RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
    if(NOT _rc EQUAL 0)
        message(FATAL_ERROR "lupdate failed (${_rc}) on ${_language}: ${_out}${_err}")
    endif()
    file(READ "${_ts}" _text)
    # Each message whose translation is unfinished, by its source text.
    string(REGEX MATCHALL "<source>[^<]*</source>[ \n]*<translation type=\"unfinished\""
           _unfinished "${_text}")
    foreach(_m IN LISTS _unfinished)
        string(REGEX REPLACE "<source>([^<]*)</source>.*" "\\1" _source "${_m}")
        string(APPEND _problems "\n  ${_language}: \"${_source}\" is not translated")
    endforeach()
    string(REGEX MATCH "Found [0-9]+ source text\\(s\\) \\(([0-9]+) new" _found "${_out}")
    if(NOT _found)
        message(FATAL_ERROR "lupdate said nothing about ${_language}: ${_out}")
    endif()
    if(NOT CMAKE_MATCH_1 EQUAL 0)
        string(APPEND _problems
               "\n  ${_language}: ${CMAKE_MATCH_1} text(s) of the program are not in the catalogue")
    endif()
endforeach()
if(_problems)
    message(FATAL_ERROR "the catalogues are not up to date; run the update_translations target "
                        "and translate:${_problems}")
endif()
message(STATUS "German and Arabic catalogues hold every text of the program, translated")
