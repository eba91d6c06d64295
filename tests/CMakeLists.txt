file(GLOB_RECURSE GLINT_UNIT_TESTS CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/src/*_test.cpp")
add_executable(glint_tests
    ${GLINT_UNIT_TESTS}
    cli_test.cpp
    farm_cli_test.cpp
    fuzz_regression_test.cpp
    hardening_test.cpp
    gltf_conformance_test.cpp
    gltf_markers_test.cpp
    obj_conformance_test.cpp
    library_test.cpp
    viewer_cli_test.cpp
    mesa_fill_rule_test.cpp
)
target_compile_definitions(glint_tests PRIVATE
    GLINT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GLINT_EXE="$<TARGET_FILE:glint>")
# Mesa's llvmpipe (OSMesa), an independent rasterizer to compare against.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
target_link_libraries(glint_tests PRIVATE glint_app glint_api glint_fuzz_targets glint_test_support nlohmann_json::nlohmann_json OpenEXR::OpenEXR
                                          PkgConfig::STB PkgConfig::OSMESA GTest::gtest_main)
add_dependencies(glint_tests glint)
include(GoogleTest)
gtest_discover_tests(glint_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The layer check itself: it must reject an include that runs up a layer and accept the same file
# where that layer is allowed.
set(layer_fixture "${CMAKE_CURRENT_SOURCE_DIR}/data/layer_check/trace")
add_test(NAME LayerCheck.RejectsAnIncludeFromAHigherLayer
         COMMAND "${CMAKE_COMMAND}" "-DLAYER_DIR=${layer_fixture}" -DALLOWED=core,scene
                 -P "${PROJECT_SOURCE_DIR}/cmake/check_layer_includes.cmake")
set_tests_properties(LayerCheck.RejectsAnIncludeFromAHigherLayer PROPERTIES
                     PASS_REGULAR_EXPRESSION "trace/upward.cpp: #include \"render/renderer.h\"")
add_test(NAME LayerCheck.AcceptsIncludesOfAllowedLayers
         COMMAND "${CMAKE_COMMAND}" "-DLAYER_DIR=${layer_fixture}" -DALLOWED=core,scene,render
                 -P "${PROJECT_SOURCE_DIR}/cmake/check_layer_includes.cmake")

# The MPI farm against one process, lost ranks included (docs/farm.md).
if(MPI_CXX_FOUND)
    add_test(NAME Farm.MpiRanksGiveTheImageOfOneProcess
             COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/farm/mpi_farm_test.sh" "$<TARGET_FILE:glint>"
                     "${CMAKE_CURRENT_BINARY_DIR}/mpi_farm_work")
    set_tests_properties(Farm.MpiRanksGiveTheImageOfOneProcess PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
endif()
