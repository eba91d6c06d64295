// The anchor of raster_bench: Mesa's llvmpipe (through OSMesa, JIT-compiled GLSL) drawing the same
// 1M-triangle bumpy torus at 1920×1080 with the same per-pixel lighting and exponential fog;
// with --shadows SIZE, the point light also casts shadows from a cube map of SIZE² faces drawn
// every frame (six passes writing the distance to the light, as glint's hard shadows test it).
// Threads are llvmpipe's own: run with LP_NUM_THREADS=1 and LP_NUM_THREADS=2.
//   LP_NUM_THREADS=1 llvmpipe_bench [--runs N] [--shadows SIZE]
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
const char* kVertexShader = R"(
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

// SHADOWS: the light reaches a point no farther from it than the nearest surface the cube map
// holds in its direction (a small relative bias against acne).
const char* kFragmentShader = R"(
uniform vec3 eye;
uniform vec3 light_position;
uniform samplerCube shadow_map;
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
#ifdef SHADOWS
    if (dist > textureCube(shadow_map, -d).r * 1.01 + 0.002) attenuation = 0.0;
#endif
    vec3 c = base * 0.05;
    float n_dot_l = dot(n, l);
    if (n_dot_l > 0.0) {
        c += base * 8.0 * n_dot_l * attenuation;
        c += vec3(0.3) * 8.0 * attenuation * pow(max(0.0, dot(n, normalize(l + to_eye))), 32.0);
    }
    float f = clamp(exp(-length(world_position - eye) * 0.2), 0.0, 1.0);
    gl_FragColor = vec4(mix(vec3(0.6, 0.65, 0.7), c, f), 1.0);
})";

// The shadow pass: the distance from the light.
const char* kDistanceFragmentShader = R"(
uniform vec3 light_position;
varying vec3 world_position;
varying vec3 world_normal;
void main() { gl_FragColor = vec4(length(world_position - light_position)); })";

GLuint compile(GLenum type, const char* source, bool shadows) {
    const std::string text =
        std::string("#version 120\n") + (shadows ? "#define SHADOWS\n" : "") + source;
    const char* lines = text.c_str();
    GLuint shader = glCreateShader(type);
    glShaderSource(shader, 1, &lines, nullptr);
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

GLuint link(const char* vertex, const char* fragment, bool shadows) {
    GLuint program = glCreateProgram();
    glAttachShader(program, compile(GL_VERTEX_SHADER, vertex, shadows));
    glAttachShader(program, compile(GL_FRAGMENT_SHADER, fragment, shadows));
    glBindAttribLocation(program, 0, "position");
    glBindAttribLocation(program, 1, "normal");
    glLinkProgram(program);
    return program;
}

void set_uniforms(GLuint program, const glint::Mat4& clip_from_world) {
    glUseProgram(program);
    glUniformMatrix4fv(glGetUniformLocation(program, "clip_from_world"), 1, GL_FALSE,
                       &clip_from_world[0][0]);
    glUniform3f(glGetUniformLocation(program, "eye"), 0.0f, 1.6f, 1.9f);
    glUniform3f(glGetUniformLocation(program, "light_position"), 1.0f, 3.0f, 2.0f);
    glUniform1i(glGetUniformLocation(program, "shadow_map"), 0);
}

// The cube map's faces, in GL's order, as cameras at the light (the up vectors give each face
// the orientation cube map lookups expect).
glint::Mat4 face_clip_from_world(int face) {
    static const glint::Vec3 kAxes[6][2] = {{{1, 0, 0}, {0, -1, 0}}, {{-1, 0, 0}, {0, -1, 0}},
                                            {{0, 1, 0}, {0, 0, 1}},  {{0, -1, 0}, {0, 0, -1}},
                                            {{0, 0, 1}, {0, -1, 0}}, {{0, 0, -1}, {0, -1, 0}}};
    const glint::Vec3 light(1.0f, 3.0f, 2.0f);
    glint::Camera camera =
        glint::Camera::look_at(light, light + kAxes[face][0], kAxes[face][1], 90.0f);
    camera.near_clip = 0.05f;
    camera.far_clip = 20.0f;
    return camera.clip_from_view(1.0f) * camera.view_from_world();
}

}  // namespace

int main(int argc, char** argv) {
    int runs = 5, shadow_size = 0;
    const int width = 1920, height = 1080;
    for (int i = 1; i < argc; ++i)
        if (std::string(argv[i]) == "--runs" && i + 1 < argc)
            runs = std::max(1, std::atoi(argv[++i]));
        else if (std::string(argv[i]) == "--shadows" && i + 1 < argc)
            shadow_size = std::max(16, std::atoi(argv[++i]));
    const bool shadows = shadow_size > 0;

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
    glint::Camera camera = glint::Camera::look_at(glint::Vec3(0, 1.6f, 1.9f), glint::Vec3(0.0f),
                                                  glint::Vec3(0, 1, 0), 50.0f);
    camera.near_clip = 0.1f;
    camera.far_clip = 20.0f;
    const GLuint lit = link(kVertexShader, kFragmentShader, shadows);
    set_uniforms(lit,
                 camera.clip_from_view(float(width) / float(height)) * camera.view_from_world());
    const GLuint distance = link(kVertexShader, kDistanceFragmentShader, false);
    GLuint cube = 0, framebuffer = 0, depth = 0;
    if (shadows) {
        glGenTextures(1, &cube);
        glBindTexture(GL_TEXTURE_CUBE_MAP, cube);
        for (int face = 0; face < 6; ++face)
            glTexImage2D(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face), 0, GL_R32F, shadow_size,
                         shadow_size, 0, GL_RED, GL_FLOAT, nullptr);
        for (GLenum p : {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER})
            glTexParameteri(GL_TEXTURE_CUBE_MAP, p, GL_NEAREST);
        for (GLenum p : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
            glTexParameteri(GL_TEXTURE_CUBE_MAP, p, GL_CLAMP_TO_EDGE);
        glGenFramebuffers(1, &framebuffer);
        glGenRenderbuffers(1, &depth);
        glBindRenderbuffer(GL_RENDERBUFFER, depth);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, shadow_size, shadow_size);
    }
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
    const GLsizei corners = GLsizei(vertices.size() / 6);

    std::vector<double> times;
    for (int run = 0; run <= runs; ++run) {  // run 0 compiles the shaders (JIT) and is not counted
        auto start = std::chrono::steady_clock::now();
        if (shadows) {
            glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
            glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
            glViewport(0, 0, shadow_size, shadow_size);
            glClearColor(1e30f, 1e30f, 1e30f, 1e30f);
            for (int face = 0; face < 6; ++face) {
                glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                       GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face), cube, 0);
                glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
                set_uniforms(distance, face_clip_from_world(face));
                glDrawArrays(GL_TRIANGLES, 0, corners);
            }
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
        }
        glUseProgram(lit);
        glViewport(0, 0, width, height);
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDrawArrays(GL_TRIANGLES, 0, corners);
        glFinish();
        if (run > 0)
            times.push_back(
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(times.begin(), times.end());
    double t = times[times.size() / 2];
    // The mean of the frame's 8-bit red channel: shadows darken it.
    double red = 0.0;
    for (size_t i = 0; i < buffer.size(); i += 4) red += buffer[i];
    fmt::print(
        "llvmpipe ({}), LP_NUM_THREADS={}{}: frame {:.1f} ms, {:.2f} Mtriangles/s, mean red "
        "{:.2f}\n",
        reinterpret_cast<const char*>(glGetString(GL_RENDERER)),
        std::getenv("LP_NUM_THREADS") ? std::getenv("LP_NUM_THREADS") : "default",
        shadows ? fmt::format(", shadow cube {}²", shadow_size) : "", t * 1e3,
        double(mesh.triangle_count()) / t * 1e-6, red / double(width * height));
    OSMesaDestroyContext(context);
    return 0;
}
