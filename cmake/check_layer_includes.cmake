# Fails when a file of one layer includes a header of a layer it may not use: the layers stand
# side by side or below each other as docs/architecture.md draws them, and nothing includes
# upwards. Run in script mode:
#   cmake -DLAYER_DIR=src/trace -DALLOWED=core,scene,film,shading,accel [-DSTAMP=file] -P ...
# Tests (*_test.cpp) may reach across layers and are not checked.
cmake_minimum_required(VERSION 3.25)
string(REPLACE "," ";" ALLOWED "${ALLOWED}")
get_filename_component(layer "${LAYER_DIR}" NAME)
file(GLOB files "${LAYER_DIR}/*.h" "${LAYER_DIR}/*.cpp" "${LAYER_DIR}/*.in")
list(FILTER files EXCLUDE REGEX "_test\\.cpp$")
set(violations "")
foreach(file IN LISTS files)
    file(STRINGS "${file}" includes REGEX "^[ \t]*#[ \t]*include[ \t]+\"[a-z_]+/")
    foreach(line IN LISTS includes)
        string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]+\"([a-z_]+)/.*$" "\\1" used "${line}")
        if(NOT used STREQUAL layer AND NOT used IN_LIST ALLOWED)
            get_filename_component(name "${file}" NAME)
            string(STRIP "${line}" line)
            list(APPEND violations "${layer}/${name}: ${line} (${layer}/ may use: ${ALLOWED})")
        endif()
    endforeach()
endforeach()
if(violations)
    list(JOIN violations "\n  " text)
    message(FATAL_ERROR "include that runs up or across a layer:\n  ${text}")
endif()
if(STAMP)
    file(WRITE "${STAMP}" "")
endif()
