file(GLOB_RECURSE GLINT_UNIT_TESTS CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/src/*_test.cpp")
add_executable(glint_tests
    ${GLINT_UNIT_TESTS}
    cli_test.cpp
    fuzz_regression_test.cpp
    gltf_conformance_test.cpp
    obj_conformance_test.cpp
)
target_include_directories(glint_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(glint_tests PRIVATE
    GLINT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GLINT_EXE="$<TARGET_FILE:glint>")
target_link_libraries(glint_tests PRIVATE glint_lib nlohmann_json::nlohmann_json OpenEXR::OpenEXR
                                          PkgConfig::STB GTest::gtest_main)
add_dependencies(glint_tests glint)
include(GoogleTest)
gtest_discover_tests(glint_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
