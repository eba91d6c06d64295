// The anchor of raster_bench: Mesa's llvmpipe (through OSMesa, JIT-compiled GLSL) drawing the same
// 1M-triangle bumpy torus at 1920×1080 with the same per-pixel lighting and exponential fog.
// Threads are llvmpipe's own: run with LP_NUM_THREADS=1 and LP_NUM_THREADS=2.
//   LP_NUM_THREADS=1 llvmpipe_bench [--runs N]
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "scene/camera.h"
#include "support/bumpy_torus.h"

namespace {

// The same lighting as glint's PhongShader (classic terms, one point light, Blinn-Phong) and
// the same exp fog by true distance.
const char* kVertexShader = R"(#version 120
attribute vec3 position;
attribute vec3 normal;
uniform mat4 clip_from_world;
varying vec3 world_position;
varying vec3 world_normal;
void main() {
    world_position = position;
    world_normal = normal;
    gl_Position = clip_from_world * vec4(position, 1.0);
})";

const char* kFragmentShader = R"(#version 120
uniform vec3 eye;
uniform vec3 light_position;
varying vec3 world_position;
varying vec3 world_normal;
void main() {
    vec3 base = vec3(0.7, 0.5, 0.3);
    vec3 n = normalize(world_normal);
    vec3 to_eye = normalize(eye - world_position);
    if (dot(n, to_eye) < 0.0) n = -n;
    vec3 d = light_position - world_position;
    float dist = length(d);
    vec3 l = d / dist;
    float attenuation = 1.0 / (dist * dist);
    vec3 c = base * 0.05;
    float n_dot_l = dot(n, l);
    if (n_dot_l > 0.0) {
        c += base * 8.0 * n_dot_l * attenuation;
        c += vec3(0.3) * 8.0 * attenuation * pow(max(0.0, dot(n, normalize(l + to_eye))), 32.0);
    }
    float f = clamp(exp(-length(world_position - eye) * 0.2), 0.0, 1.0);
    gl_FragColor = vec4(mix(vec3(0.6, 0.65, 0.7), c, f), 1.0);
})";

GLuint compile(GLenum type, const char* source) {
    GLuint shader = glCreateShader(type);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        fmt::print(stderr, "shader: {}\n", log);
        std::exit(1);
    }
    return shader;
}

}  // namespace

int main(int argc, char** argv) {
    int runs = 5;
    const int width = 1920, height = 1080;
    for (int i = 1; i < argc; ++i)
        if (std::string(argv[i]) == "--runs" && i + 1 < argc)
            runs = std::max(1, std::atoi(argv[++i]));

    OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    std::vector<unsigned char> buffer(size_t(width) * height * 4);
    if (!context || !OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
        fmt::print(stderr, "cannot create an OSMesa context\n");
        return 1;
    }
    // Faceted corners, three per triangle, exactly as glint's rasterizer draws the mesh.
    glint::TriangleMesh mesh = glint::make_bumpy_torus(1000, 500);
    std::vector<float> vertices;
    vertices.reserve(mesh.indices.size() * 6);
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        glint::Vec3 a = mesh.positions[mesh.indices[3 * t]],
                    b = mesh.positions[mesh.indices[3 * t + 1]],
                    c = mesh.positions[mesh.indices[3 * t + 2]];
        glint::Vec3 n = glm::normalize(glm::cross(b - a, c - a));
        for (glint::Vec3 p : {a, b, c})
            vertices.insert(vertices.end(), {p.x, p.y, p.z, n.x, n.y, n.z});
    }
    GLuint program = glCreateProgram();
    glAttachShader(program, compile(GL_VERTEX_SHADER, kVertexShader));
    glAttachShader(program, compile(GL_FRAGMENT_SHADER, kFragmentShader));
    glBindAttribLocation(program, 0, "position");
    glBindAttribLocation(program, 1, "normal");
    glLinkProgram(program);
    glUseProgram(program);
    glint::Camera camera = glint::Camera::look_at(glint::Vec3(0, 1.6f, 1.9f), glint::Vec3(0.0f),
                                                  glint::Vec3(0, 1, 0), 50.0f);
    camera.near_clip = 0.1f;
    camera.far_clip = 20.0f;
    glint::Mat4 clip_from_world =
        camera.clip_from_view(float(width) / float(height)) * camera.view_from_world();
    glUniformMatrix4fv(glGetUniformLocation(program, "clip_from_world"), 1, GL_FALSE,
                       &clip_from_world[0][0]);
    glUniform3f(glGetUniformLocation(program, "eye"), 0.0f, 1.6f, 1.9f);
    glUniform3f(glGetUniformLocation(program, "light_position"), 1.0f, 3.0f, 2.0f);
    GLuint vbo;
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(float)), vertices.data(),
                 GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                          reinterpret_cast<void*>(3 * sizeof(float)));
    glEnable(GL_DEPTH_TEST);
    glViewport(0, 0, width, height);

    std::vector<double> times;
    for (int run = 0; run <= runs; ++run) {  // run 0 compiles the shaders (JIT) and is not counted
        auto start = std::chrono::steady_clock::now();
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDrawArrays(GL_TRIANGLES, 0, GLsizei(vertices.size() / 6));
        glFinish();
        if (run > 0)
            times.push_back(
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(times.begin(), times.end());
    double t = times[times.size() / 2];
    fmt::print("llvmpipe ({}), LP_NUM_THREADS={}: frame {:.1f} ms, {:.2f} Mtriangles/s\n",
               reinterpret_cast<const char*>(glGetString(GL_RENDERER)),
               std::getenv("LP_NUM_THREADS") ? std::getenv("LP_NUM_THREADS") : "default", t * 1e3,
               double(mesh.triangle_count()) / t * 1e-6);
    OSMesaDestroyContext(context);
    return 0;
}
