# glint_layer(NAME USES layer... SOURCES file... [LIBRARIES target...] [PRIVATE_LIBRARIES ...]
#             [HEADERS folder...])
# One static library per folder of src/, linked to the layers it USES and to nothing else; the
# same list decides which folders its files may include, checked before it compiles, so an
# include that runs up a layer fails the build. HEADERS names include folders outside src/ that
# it may include too (the public API's include/glint).
set(GLINT_LAYER_CHECK "${CMAKE_CURRENT_LIST_DIR}/check_layer_includes.cmake")

function(glint_layer name)
    cmake_parse_arguments(PARSE_ARGV 1 L "" "" "USES;SOURCES;LIBRARIES;PRIVATE_LIBRARIES;HEADERS")
    set(dir "${CMAKE_CURRENT_SOURCE_DIR}/${name}")
    file(GLOB layer_files CONFIGURE_DEPENDS "${dir}/*.h" "${dir}/*.cpp" "${dir}/*.in")
    set(stamp "${CMAKE_CURRENT_BINARY_DIR}/${name}.includes-checked")
    set(allowed_folders ${L_USES})
    foreach(folder IN LISTS L_HEADERS)
        get_filename_component(folder_name "${folder}" NAME)
        list(APPEND allowed_folders "${folder_name}")
    endforeach()
    string(REPLACE ";" "," allowed "${allowed_folders}")
    add_custom_command(
        OUTPUT "${stamp}"
        COMMAND "${CMAKE_COMMAND}" "-DLAYER_DIR=${dir}" "-DALLOWED=${allowed}" "-DSTAMP=${stamp}"
                -P "${GLINT_LAYER_CHECK}"
        DEPENDS ${layer_files} "${GLINT_LAYER_CHECK}"
        COMMENT "Checking the includes of src/${name}/")
    add_custom_target(glint_${name}_includes DEPENDS "${stamp}")

    add_library(glint_${name} STATIC ${L_SOURCES})
    add_dependencies(glint_${name} glint_${name}_includes)
    target_include_directories(glint_${name} PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
    list(TRANSFORM L_USES PREPEND glint_ OUTPUT_VARIABLE used_targets)
    target_link_libraries(glint_${name} PUBLIC ${used_targets} ${L_LIBRARIES}
                                        PRIVATE ${L_PRIVATE_LIBRARIES})
    set_property(GLOBAL APPEND PROPERTY GLINT_LAYERS "${name}|${L_USES}")
endfunction()
