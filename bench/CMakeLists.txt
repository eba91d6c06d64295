add_executable(ray_bench ray_bench.cpp)
target_link_libraries(ray_bench PRIVATE glint_lib)
target_compile_definitions(ray_bench PRIVATE GLINT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")

add_executable(raster_bench raster_bench.cpp)
target_link_libraries(raster_bench PRIVATE glint_lib)
