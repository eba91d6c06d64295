include(GlintLayer)

file(READ "${PROJECT_SOURCE_DIR}/scenes/default.json" GLINT_DEFAULT_SCENE)
configure_file(io/default_scene.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/default_scene.cpp" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/scenes/default.json")

# The layers, bottom up (docs/architecture.md). trace/, raster/, radiosity/ and visibility/ stand
# side by side; render/ combines them; app/ wires render/ to the command line.
glint_layer(core
    SOURCES core/error.cpp core/file_writer.cpp core/memory_budget.cpp core/parallel.cpp core/progress.cpp
            core/transform.cpp
    LIBRARIES glm::glm fmt::fmt TBB::tbb)
target_compile_definitions(glint_core PUBLIC GLM_ENABLE_EXPERIMENTAL)

glint_layer(scene USES core
    SOURCES scene/camera.cpp scene/mesh_tangents.cpp scene/scene.cpp scene/scene_checks.cpp scene/scene_fingerprint.cpp
            scene/t_junctions.cpp scene/tessellation.cpp
            scene/triangulate.cpp)

glint_layer(film USES core
    SOURCES film/partial_film.cpp film/partial_film_io.cpp film/pixel_filter.cpp film/share_set.cpp
            film/tone_map.cpp)

glint_layer(io USES core scene film
    SOURCES io/environment_map.cpp io/file_reader.cpp io/glb_container.cpp io/gltf_accessor.cpp io/gltf_camera_light.cpp io/gltf_instancing.cpp
            io/gltf_json_check.cpp io/gltf_loader.cpp io/gltf_material.cpp io/gltf_material_layers.cpp io/gltf_texture_transform.cpp io/gltf_validate.cpp io/image_io.cpp io/json_fog.cpp
            io/json_scene_loader.cpp io/json_value.cpp io/json_visibility.cpp
            io/obj_line_index.cpp io/obj_loader.cpp io/bump_map.cpp io/pbrt_loader.cpp io/pbrt_tokens.cpp io/ply_loader.cpp io/scene_loader.cpp
            "${CMAKE_CURRENT_BINARY_DIR}/default_scene.cpp"
    LIBRARIES nlohmann_json::nlohmann_json
    PRIVATE_LIBRARIES TinyGLTF::TinyGLTF tinyobjloader::tinyobjloader OpenEXR::OpenEXR
                      PkgConfig::STB)

glint_layer(shading USES core scene
    SOURCES shading/area_lights.cpp shading/environment_light.cpp shading/image_based_lighting.cpp
            shading/light_sampler.cpp shading/sphere_lights.cpp
            shading/mip_texture.cpp)

glint_layer(accel USES core scene
    SOURCES accel/accelerator.cpp accel/brute_force.cpp accel/bvh.cpp accel/bvh_accelerator.cpp
            accel/embree_accelerator.cpp accel/instance_intersect.cpp accel/surface.cpp
    PRIVATE_LIBRARIES embree)

glint_layer(trace USES core scene film shading accel
    SOURCES trace/aov_renderer.cpp trace/camera_ray_passes.cpp trace/camera_rays.cpp trace/direct_lighting.cpp
            trace/integrator.cpp trace/light_tracer.cpp trace/mlt_renderer.cpp
            trace/path_tracer.cpp trace/progressive_renderer.cpp
            trace/texture_footprint.cpp trace/whitted.cpp)

glint_layer(raster USES core scene film shading
    SOURCES raster/fog_tessellation.cpp raster/raster_renderer.cpp raster/rasterizer.cpp raster/shadow_maps.cpp raster/area_light_shading.cpp raster/screen_space_ao.cpp raster/msaa.cpp raster/tile_depth.cpp raster/triangle_setup.cpp raster/deferred_lighting.cpp)

glint_layer(radiosity USES core scene shading accel
    SOURCES radiosity/patch_mesh.cpp radiosity/radiosity_lookup.cpp
            radiosity/radiosity_solver.cpp)

glint_layer(visibility USES core scene film
    SOURCES visibility/camera_path.cpp visibility/cull_report.cpp visibility/culler.cpp
            visibility/debug_views.cpp visibility/depth_occluders.cpp
            visibility/level_generator.cpp visibility/occlusion_buffer.cpp
            visibility/anti_portal_finder.cpp visibility/zone_basins.cpp
            visibility/zone_boxes.cpp visibility/zone_finder.cpp visibility/zone_grid.cpp
            visibility/zone_grid_meshes.cpp visibility/zone_portals.cpp)

glint_layer(render USES core scene film io shading accel trace raster radiosity visibility
    SOURCES render/live_view.cpp render/method.cpp render/method_limits.cpp render/radiosity_views.cpp render/raster_view.cpp
            render/ray_methods.cpp render/render_job.cpp render/render_options.cpp render/renderer.cpp)

# The interactive viewer (glint view): SDL2 for the window, Dear ImGui for its panel.
glint_layer(viewer USES core scene film io render visibility accel
    SOURCES viewer/fly_camera.cpp viewer/imgui_sdl_draw.cpp viewer/input_log.cpp
            viewer/view_state.cpp viewer/viewer_loop.cpp viewer/viewer_panel.cpp
            viewer/viewer_session.cpp viewer/viewer_window.cpp
    PRIVATE_LIBRARIES PkgConfig::SDL2 PkgConfig::IMGUI)

# The farm's scheduling; its MPI transport where MPI was found (docs/farm.md).
set(GLINT_FARM_SOURCES farm/chunking.cpp)
set(GLINT_APP_SOURCES app/farm_commands.cpp app/info_command.cpp app/interrupt.cpp
    app/level_commands.cpp app/render_command.cpp app/view_command.cpp app/zone_command.cpp)
if(MPI_CXX_FOUND)
    list(APPEND GLINT_FARM_SOURCES farm/mpi_farm.cpp)
    list(APPEND GLINT_APP_SOURCES app/mpi_commands.cpp)
endif()
glint_layer(farm USES core film SOURCES ${GLINT_FARM_SOURCES}
    LIBRARIES $<$<BOOL:${MPI_CXX_FOUND}>:MPI::MPI_CXX>)

glint_layer(app USES core scene film io render trace raster radiosity visibility farm viewer
    SOURCES ${GLINT_APP_SOURCES}
    PRIVATE_LIBRARIES CLI11::CLI11)
if(MPI_CXX_FOUND)
    target_compile_definitions(glint_app PUBLIC GLINT_HAVE_MPI)
endif()

# The public API (include/glint, docs/api.md) over the layers, and libglint.so, the library an
# embedding program links: it carries the layers and their dependencies, and exports only the
# API (the layers' symbols stay inside).
set(GLINT_API_SOURCES api/image.cpp api/render.cpp api/scene.cpp api/version.cpp)
glint_layer(api USES core scene film io render trace
    SOURCES ${GLINT_API_SOURCES}
    HEADERS "${PROJECT_SOURCE_DIR}/include/glint")
target_include_directories(glint_api PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>")

add_library(glint_shared SHARED ${GLINT_API_SOURCES})
set_target_properties(glint_shared PROPERTIES OUTPUT_NAME glint EXPORT_NAME glint
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_compile_definitions(glint_shared PRIVATE GLINT_VERSION="${PROJECT_VERSION}")
target_compile_definitions(glint_api PRIVATE GLINT_VERSION="${PROJECT_VERSION}")
target_include_directories(glint_shared PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>"
                                               "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_include_directories(glint_shared PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(glint_shared PRIVATE $<BUILD_INTERFACE:glint_render>)
target_link_options(glint_shared PRIVATE "LINKER:--exclude-libs,ALL")
set_target_properties(glint_shared PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_compile_features(glint_shared PUBLIC cxx_std_20)
add_library(glint::glint ALIAS glint_shared)

add_executable(glint app/main.cpp)
target_compile_definitions(glint PRIVATE GLINT_VERSION="${PROJECT_VERSION}")
target_link_libraries(glint PRIVATE glint_app CLI11::CLI11)
install(TARGETS glint)
include(GlintInstall)
