#include "scene/scene_fingerprint.h"

#include "core/fnv1a.h"

namespace glint {

namespace {

// Field by field: a struct's padding bytes are not part of what an image depends on.
void add_texture_ref(Fnv1a& h, const TextureRef& t) {
    h.value(t.texture);
    h.value(t.uv_set);
    h.value(t.uv_transform);
}

void add_material(Fnv1a& h, const Material& m) {
    for (const Color& c : {m.base_color, m.ambient, m.diffuse, m.specular, m.emission}) h.value(c);
    for (float f : {m.alpha, m.alpha_cutoff, m.shininess, m.reflectivity, m.transmission, m.ior,
                    m.metallic, m.roughness, m.normal_scale, m.occlusion_strength})
        h.value(f);
    h.value(m.alpha_mode);
    for (const TextureRef* t :
         {&m.base_color_map, &m.emission_map, &m.transmission_map, &m.metallic_roughness_map,
          &m.normal_map, &m.occlusion_map, &m.clearcoat.factor_map, &m.clearcoat.roughness_map,
          &m.clearcoat.normal_map, &m.sheen.color_map, &m.sheen.roughness_map,
          &m.specular_layer.factor_map, &m.specular_layer.color_map})
        add_texture_ref(h, *t);
    for (float f :
         {m.clearcoat.factor, m.clearcoat.roughness, m.clearcoat.normal_scale, m.sheen.roughness,
          m.specular_layer.factor, m.volume.thickness, m.volume.attenuation_distance})
        h.value(f);
    for (const Color& c : {m.sheen.color, m.specular_layer.color, m.volume.attenuation_color})
        h.value(c);
    for (bool b : {m.two_sided_emission, m.one_sided, m.unlit, m.metallic_roughness}) h.value(b);
}

void add_fog(Fnv1a& h, const FogSettings& f) {
    h.value(f.mode);
    h.value(f.distance);
    h.value(f.evaluation);
    for (float v : {f.start, f.end, f.density}) h.value(v);
    h.value(f.plane);
    h.value(f.color);
    h.value(f.vertex_tessellation);
    h.value(f.vertex_tolerance);
    h.value(f.apply_to_background);
    const HeightFog& height = f.height;
    h.value(height.enabled);
    h.value(height.layer_count);
    for (const HeightFogLayer& layer : height.layers)
        for (float v : {layer.density, layer.falloff, layer.height}) h.value(v);
    for (float v : {height.start_distance, height.max_opacity, height.cutoff_distance,
                    height.directional_exponent, height.directional_start_distance})
        h.value(v);
    h.value(height.inscattering);
    h.value(height.directional_inscattering);
}

// Culling never changes the image, but a level's zones decide what the rasterizer draws when it
// is wrong, and a farm's parts must agree on everything.
void add_level(Fnv1a& h, const VisibilityLevel& level) {
    for (const Zone& zone : level.zones) h.values(zone.boxes);
    for (const Portal& portal : level.portals) {
        h.values(portal.vertices);
        h.value(portal.zones);
        h.value(portal.open);
    }
    for (const AntiPortal& anti : level.anti_portals) {
        h.values(anti.vertices);
        for (const std::vector<Vec3>& hole : anti.holes) h.values(hole);
        h.value(anti.zone);
    }
    h.values(level.camera_path);
}

}  // namespace

uint64_t scene_fingerprint(const Scene& scene) {
    Fnv1a h;
    for (const TriangleMesh& mesh : scene.meshes) {
        h.values(mesh.positions);
        h.values(mesh.normals);
        h.values(mesh.uvs);
        h.values(mesh.uvs1);
        h.values(mesh.colors);
        h.values(mesh.tangents);
        h.values(mesh.indices);
        h.values(mesh.face_materials);
    }
    h.values(scene.spheres);
    h.values(scene.planes);
    h.values(scene.polygons);
    h.values(scene.polygon_vertices);
    h.values(scene.boxes);
    for (const Instance& inst : scene.instances) {
        h.value(inst.kind);
        h.value(inst.shape);
        h.value(inst.world_from_object.matrix);
        h.value(inst.material);
        h.value(inst.override_face_materials);
    }
    for (const Material& m : scene.materials) add_material(h, m);
    for (const Texture& t : scene.textures) {
        h.value(t.width);
        h.value(t.height);
        h.values(t.texels);
        for (TextureWrap wrap : {t.sampler.wrap_u, t.sampler.wrap_v}) h.value(wrap);
        for (bool b : {t.sampler.nearest, t.sampler.mipmaps}) h.value(b);
    }
    h.values(scene.lights);
    h.value(scene.ambient_light);
    h.value(scene.camera.world_from_view);
    h.value(scene.camera.projection);
    h.value(scene.camera.vertical_fov_degrees);
    h.value(scene.camera.ortho_height);
    h.value(scene.camera.aperture_radius);
    h.value(scene.camera.focus_distance);
    h.value(scene.camera.near_clip);
    h.value(scene.camera.far_clip);
    h.value(scene.background);
    h.value(scene.environment.map);
    h.value(scene.environment.intensity);
    h.value(scene.environment.rotation_degrees);
    add_fog(h, scene.fog);
    add_level(h, scene.level);
    return h.hash();
}

}  // namespace glint
