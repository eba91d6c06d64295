# The fuzz targets, shared by the libFuzzer harnesses and the regression test that replays every
# finding in tests/data/fuzz.
add_library(glint_fuzz_targets STATIC fuzz_targets.cpp)
target_include_directories(glint_fuzz_targets PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(glint_fuzz_targets PUBLIC glint_render)

if(GLINT_BUILD_FUZZERS)
    foreach(target gltf obj ply pbrt json_scene level checkpoint)
        add_executable(${target}_fuzzer fuzzer_main.cpp)
        target_compile_definitions(${target}_fuzzer PRIVATE GLINT_FUZZ_TARGET="${target}")
        target_link_libraries(${target}_fuzzer PRIVATE glint_fuzz_targets)
        target_link_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer)
    endforeach()
endif()
