#pragma once

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "raster/shader.h"
#include "scene/material.h"
#include "shading/material_texels.h"

namespace glint {

// What the deferred pipeline's geometry pass keeps of the surface that won each pixel, for its
// lighting pass (deferred_lighting.h). The point is stored, not reconstructed from depth, so that
// the lighting pass reads the shadow maps at exactly the point forward shading reads them (a
// reconstruction's rounding flips shadow tests on the texels along an edge). The normals are
// those shading uses, normal map applied and turned to the side seen; the texels are the
// material's maps at the pixel's footprint with the vertex colour, the factors stay in the
// material (`material`, an index into the scene's).
struct GBufferTexel {
    Vec3 position;  // world space
    Vec3 normal;
    Color base;  // base colour texture × vertex colour
    float metallic, roughness, occlusion;
    Color emission;  // the emission texture: multiplies the material's emission
    float fog;       // the fog value carried from the vertices (carried_fog); 0 without fog
    uint32_t material;
};

// The texels of the layers only some metallic-roughness materials have (clear coat, sheen, a
// textured specular layer or transmission), in a second plane kept only when a scene has such
// materials.
struct GBufferLayers {
    float transmission;
    Vec3 coat_normal;
    float clearcoat, clearcoat_roughness;
    Color sheen_color;
    float sheen_roughness;
    float specular;
    Color specular_color;
};

// Whether a material's shading reads texels beyond GBufferTexel's. Without them those texels
// are 1 (read_surface_texels' fallbacks), which is what the lighting pass then takes, and the
// coat's normal is not read (the coat's factor is 0).
inline bool needs_g_buffer_layers(const Material& m) {
    return m.metallic_roughness &&
           (m.clearcoat.factor > 0.0f || max_component(m.sheen.color) > 0.0f ||
            m.specular_layer.factor_map.present() || m.specular_layer.color_map.present() ||
            (m.transmission > 0.0f && m.transmission_map.present()));
}

struct GBuffer {
    std::vector<GBufferTexel> surface;  // one per pixel
    std::vector<GBufferLayers> layers;  // one per pixel, or none

    void resize(size_t pixels, bool with_layers) {
        surface.resize(pixels);
        layers.resize(with_layers ? pixels : 0);
    }

    void store(size_t at, uint32_t material, Vec3 position, const SurfaceNormals& normals,
               const SurfaceTexels& t, float fog) {
        surface[at] = {position,    normals.shading, t.base, t.metallic, t.roughness,
                       t.occlusion, t.emission,      fog,    material};
        if (!layers.empty())
            layers[at] = {t.transmission, normals.coat,      t.clearcoat, t.clearcoat_roughness,
                          t.sheen_color,  t.sheen_roughness, t.specular,  t.specular_color};
    }
    // What store() kept, as the texels and normals shading reads (the rest are the defaults:
    // alpha 1, the geometry already decided coverage).
    void load(size_t at, bool with_layers, SurfaceTexels& t, SurfaceNormals& normals) const {
        const GBufferTexel& g = surface[at];
        t.base = g.base;
        t.metallic = g.metallic;
        t.roughness = g.roughness;
        t.occlusion = g.occlusion;
        t.emission = g.emission;
        normals = {g.normal, g.normal};
        if (!with_layers) return;
        const GBufferLayers& l = layers[at];
        t.transmission = l.transmission;
        normals.coat = l.coat_normal;
        t.clearcoat = l.clearcoat;
        t.clearcoat_roughness = l.clearcoat_roughness;
        t.sheen_color = l.sheen_color;
        t.sheen_roughness = l.sheen_roughness;
        t.specular = l.specular;
        t.specular_color = l.specular_color;
    }
};

// A shader that fills the G-buffer: `Vec4 pixel(const Fragment&, GBuffer&, size_t pixel) const`
// takes the place of pixel(fragment) where the target has a G-buffer. It stores the pixel's
// texel only where the fragment covers it, and returns the coverage (the colour is the lighting
// pass's to write).
template <typename S>
concept GBufferWriter = requires(const S& s, const Fragment& f, GBuffer& g, size_t at) {
    { s.pixel(f, g, at) } -> std::same_as<Vec4>;
};

}  // namespace glint
