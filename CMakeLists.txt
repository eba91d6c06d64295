cmake_minimum_required(VERSION 3.25)
project(glint VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The layers also go into libglint.so (src/CMakeLists.txt), so they are position-independent.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
include(GNUInstallDirs)

option(GLINT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GLINT_BUILD_BENCH "Build the benchmarks under bench/" OFF)
option(GLINT_BUILD_FUZZERS "Build the libFuzzer harnesses (needs clang)" OFF)

find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(OpenEXR 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(embree 3 REQUIRED)
find_package(PkgConfig REQUIRED)
option(GLINT_MPI "Build the MPI render farm (glint render --mpi) where MPI is found" ON)
if(GLINT_MPI)
    set(MPI_CXX_SKIP_MPICXX ON)  # the C API only, not the removed C++ bindings
    find_package(MPI COMPONENTS CXX)
    if(NOT MPI_CXX_FOUND)
        message(STATUS "MPI not found: glint is built without --mpi (install libopenmpi-dev)")
    endif()
endif()
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET sdl2)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow)
# glint never reads errno after a math function nor traps on floating-point exceptions; without
# both the compiler may turn loops of square roots, divisions and selects (the rasterizer's
# fragment batches) into SIMD instructions. Neither changes a result.
add_compile_options(-fno-math-errno -fno-trapping-math)
# a·b + c stays two roundings, never one fused multiply-add: the hot loops are compiled for
# several vector widths (core/vector_clones.h), and FMA exists only in some, so fusing would
# make images depend on the CPU.
add_compile_options(-ffp-contract=off)
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")

add_subdirectory(src)

if(GLINT_BUILD_TESTS OR GLINT_BUILD_BENCH)
    add_subdirectory(tests/support)
endif()

if(GLINT_BUILD_TESTS)
    enable_testing()
    find_package(GTest REQUIRED)
    add_subdirectory(tests)
endif()

# Off in the sanitizer presets: a sanitized module cannot load into an unsanitized interpreter.
option(GLINT_PYTHON "Build the Python module (python/)" ON)
if(GLINT_PYTHON)
    add_subdirectory(python)
endif()

if(GLINT_BUILD_BENCH)
    add_subdirectory(bench)
endif()

if(GLINT_BUILD_TESTS OR GLINT_BUILD_FUZZERS)
    add_subdirectory(fuzz)
endif()
