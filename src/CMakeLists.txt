file(READ "${PROJECT_SOURCE_DIR}/scenes/default.json" GLINT_DEFAULT_SCENE)
configure_file(io/default_scene.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/default_scene.cpp" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/scenes/default.json")

add_library(glint_lib STATIC
    core/parallel.cpp
    core/progress.cpp
    core/transform.cpp
    scene/camera.cpp
    scene/scene.cpp
    scene/scene_fingerprint.cpp
    scene/procedural_mesh.cpp
    scene/triangulate.cpp
    accel/accelerator.cpp
    accel/brute_force.cpp
    accel/bvh.cpp
    accel/bvh_accelerator.cpp
    accel/embree_accelerator.cpp
    accel/instance_intersect.cpp
    accel/surface.cpp
    film/checkpoint.cpp
    film/pixel_filter.cpp
    film/tone_map.cpp
    io/file_reader.cpp
    io/glb_container.cpp
    io/gltf_accessor.cpp
    io/gltf_camera_light.cpp
    io/gltf_loader.cpp
    io/gltf_validate.cpp
    io/image_io.cpp
    io/json_fog.cpp
    io/json_visibility.cpp
    visibility/camera_path.cpp
    visibility/culler.cpp
    visibility/cull_report.cpp
    visibility/debug_views.cpp
    visibility/level_generator.cpp
    io/json_scene_loader.cpp
    io/json_value.cpp
    io/obj_line_index.cpp
    io/obj_loader.cpp
    io/scene_loader.cpp
    trace/camera_rays.cpp
    trace/integrator.cpp
    raster/raster_renderer.cpp
    raster/scene_geometry.cpp
    raster/triangle_setup.cpp
    trace/direct_lighting.cpp
    trace/light_tracer.cpp
    trace/path_tracer.cpp
    trace/progressive_renderer.cpp
    trace/mlt_renderer.cpp
    trace/camera_ray_image.cpp
    radiosity/patch_mesh.cpp
    radiosity/radiosity_solver.cpp
    radiosity/radiosity_view.cpp
    trace/renderer.cpp
    trace/sample_stream.cpp
    trace/whitted.cpp
    shading/area_lights.cpp
    shading/light_sampler.cpp
    shading/material_bsdf.cpp
    shading/mip_texture.cpp
    "${CMAKE_CURRENT_BINARY_DIR}/default_scene.cpp"
)
target_include_directories(glint_lib PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(glint_lib PUBLIC GLM_ENABLE_EXPERIMENTAL)
target_link_libraries(glint_lib
    PUBLIC glm::glm fmt::fmt TBB::tbb
    PRIVATE nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF tinyobjloader::tinyobjloader
            OpenEXR::OpenEXR PkgConfig::STB embree)

add_executable(glint app/main.cpp app/render_command.cpp app/info_command.cpp app/interrupt.cpp
                     app/level_commands.cpp)
target_compile_definitions(glint PRIVATE GLINT_VERSION="${PROJECT_VERSION}")
target_link_libraries(glint PRIVATE glint_lib CLI11::CLI11)
install(TARGETS glint)
