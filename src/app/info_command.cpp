#include <fmt/core.h>

#include "app/commands.h"
#include "io/scene_loader.h"

namespace glint {

void add_info_options(CLI::App& cmd, InfoArgs& a) {
    cmd.add_option("scene", a.scene, "Scene file (.json, .gltf, .glb, .obj, .ply, .pbrt)")
        ->required();
}

int run_info(const InfoArgs& args) {
    Diagnostics diagnostics;
    Scene scene = load_scene(args.scene, diagnostics);
    for (const std::string& w : diagnostics.warnings) fmt::print(stderr, "warning: {}\n", w);
    SceneCounts c = scene.counts();
    fmt::print("scene:      {}\n", args.scene);
    fmt::print("objects:    {}\n", c.objects);
    fmt::print("triangles:  {}\n", c.triangles);
    fmt::print("polygons:   {}\n", c.polygons);
    fmt::print("spheres:    {}\n", c.spheres);
    fmt::print("planes:     {}\n", c.planes);
    fmt::print("boxes:      {}\n", c.boxes);
    fmt::print("lights:     {}\n", c.lights);
    fmt::print("materials:  {} ({} emissive)\n", c.materials, c.emissive_materials);
    fmt::print("textures:   {}\n", c.textures);
    Bounds3 b = scene.finite_bounds();
    if (b.empty())
        fmt::print("bounds:     empty\n");
    else
        fmt::print("bounds:     ({:g}, {:g}, {:g}) .. ({:g}, {:g}, {:g}){}\n", b.min.x, b.min.y,
                   b.min.z, b.max.x, b.max.y, b.max.z,
                   c.planes ? " (infinite planes not included)" : "");
    return 0;
}

}  // namespace glint
