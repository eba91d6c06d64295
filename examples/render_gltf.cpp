// Loads a glTF file, moves the camera, renders with the path tracer and writes an EXR.
//   render_gltf MODEL.gltf OUT.exr
#include <cstdio>

#include <glint/glint.h>

int main(int argc, char** argv) {
    if (argc != 3) return std::fprintf(stderr, "usage: render_gltf MODEL.gltf OUT.exr\n"), 2;
    try {
        glint::api::Scene scene = glint::api::Scene::load(argv[1]);
        glint::api::Camera camera = scene.camera();
        camera.eye = {camera.eye[0] * 1.5f, camera.eye[1] * 1.5f, camera.eye[2] * 1.5f};
        scene.set_camera(camera);
        glint::api::RenderOptions options;
        options.set("integrator", "path").set("spp", 16).set("width", 320).set("height", 240);
        options.set("aov", "albedo,normal,depth");
        glint::api::RenderResult result = glint::api::render(scene, options);
        glint::api::write(result.image, argv[2]);
        std::printf("%s: %dx%d, %d channels\n", argv[2], result.image.width(),
                    result.image.height(), result.image.channel_count());
    } catch (const glint::api::Error& e) {
        return std::fprintf(stderr, "render_gltf: %s\n", e.what()), 2;
    }
}
