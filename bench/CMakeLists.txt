add_executable(ray_bench ray_bench.cpp)
target_link_libraries(ray_bench PRIVATE glint_render glint_test_support)
target_compile_definitions(ray_bench PRIVATE GLINT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")

add_executable(raster_bench raster_bench.cpp)
target_link_libraries(raster_bench PRIVATE glint_render glint_test_support)

# The rasterizer's anchor: Mesa's llvmpipe through OSMesa (Debian's libosmesa6-dev).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_executable(llvmpipe_bench llvmpipe_bench.cpp)
target_link_libraries(llvmpipe_bench PRIVATE glint_render glint_test_support PkgConfig::OSMESA)

# Relative MSE of a rendered image against a reference (the path-tracing comparison).
add_executable(image_compare image_compare.cpp)
target_link_libraries(image_compare PRIVATE glint_render glint_test_support)

# Visibility culling along generated levels' camera paths (zones, portals, anti-portals).
add_executable(visibility_bench visibility_bench.cpp)
target_link_libraries(visibility_bench PRIVATE glint_render glint_test_support)

# Cracks where meshes meet: the raster normals view of generated levels against ray casting.
add_executable(raster_seams raster_seams.cpp)
target_link_libraries(raster_seams PRIVATE glint_render glint_test_support)

# The viewer's frame loop along a generated level's camera path (glint view).
add_executable(viewer_bench viewer_bench.cpp)
target_link_libraries(viewer_bench PRIVATE glint_viewer glint_render glint_test_support)

# Many lights: forward against deferred shading with lights culled per tile.
add_executable(lights_bench lights_bench.cpp)
target_link_libraries(lights_bench PRIVATE glint_render)

# Zones found in plain geometry (gen-zones) against the generator's: time, memory, culling.
add_executable(zones_bench zones_bench.cpp)
target_link_libraries(zones_bench PRIVATE glint_render glint_test_support)
