# Built against an installed glint (docs/api.md):
#   cmake -S examples -B build/examples -DCMAKE_PREFIX_PATH=/where/glint/is/installed
cmake_minimum_required(VERSION 3.25)
project(glint_examples LANGUAGES CXX)

find_package(glint 0.1 REQUIRED)
add_executable(render_gltf render_gltf.cpp)
target_link_libraries(render_gltf PRIVATE glint::glint)
