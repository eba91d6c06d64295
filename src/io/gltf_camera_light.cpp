#include "io/gltf_camera_light.h"

#include <cmath>

#include "core/error.h"

namespace glint {

void validate_gltf_camera(const tinygltf::Camera& c, const std::string& source,
                          const std::string& place) {
    auto fail = [&](const std::string& where, const std::string& what) {
        throw InputError(source, where, what);
    };
    if (c.type == "orthographic") {
        const auto& o = c.orthographic;
        if (o.xmag == 0.0 || o.ymag == 0.0 || !std::isfinite(o.xmag) || !std::isfinite(o.ymag))
            fail(place + ".orthographic", "xmag and ymag must be finite and non-zero");
        if (!(o.zfar > o.znear && o.znear >= 0.0 && std::isfinite(o.zfar)))
            fail(place + ".orthographic", "needs 0 <= znear < zfar");
        return;
    }
    if (c.type != "perspective") fail(place + ".type", "unknown camera type '" + c.type + "'");
    const auto& p = c.perspective;
    if (!(p.yfov > 0.0 && p.yfov < glm::pi<double>()))
        fail(place + ".perspective.yfov", "must be in (0, pi)");
    if (!(p.znear > 0.0 && std::isfinite(p.znear)))
        fail(place + ".perspective.znear", "must be positive");
    if (p.zfar != 0.0 && !(p.zfar > p.znear))
        fail(place + ".perspective.zfar", "must be greater than znear");
    if (p.aspectRatio != 0.0 && !(p.aspectRatio > 0.0 && std::isfinite(p.aspectRatio)))
        fail(place + ".perspective.aspectRatio", "must be positive");
}

Camera gltf_camera(const tinygltf::Camera& c, const glm::dmat4& world) {
    Camera camera;
    glm::dvec3 x = glm::normalize(glm::dvec3(world[0])), y = glm::normalize(glm::dvec3(world[1]));
    glm::dvec3 z = glm::normalize(glm::cross(x, y));
    y = glm::cross(z, x);
    camera.world_from_view =
        Mat4(glm::dmat4(glm::dvec4(x, 0), glm::dvec4(y, 0), glm::dvec4(z, 0), world[3]));
    // aspectRatio and xmag are not kept: glint's pixels are square, so the image's width and
    // height give the view's shape (a 1.5 camera rendered 4:3 would otherwise be stretched).
    if (c.type == "orthographic") {
        const auto& o = c.orthographic;
        camera.projection = Projection::kOrthographic;
        camera.ortho_height = float(2.0 * std::fabs(o.ymag));
        camera.near_clip = float(o.znear);
        camera.far_clip = float(o.zfar);
        return camera;
    }
    const auto& p = c.perspective;
    camera.vertical_fov_degrees = float(glm::degrees(p.yfov));
    camera.near_clip = float(p.znear);
    // An infinite projection (no zfar) still needs a far plane for the rasterizer's depth range.
    camera.far_clip = p.zfar > 0.0 ? float(p.zfar) : float(p.znear) * 1e7f;
    return camera;
}

Light convert_gltf_light(const tinygltf::Light& g, const std::string& source,
                         const std::string& place) {
    auto fail = [&](const std::string& where, const std::string& what) {
        throw InputError(source, where, what);
    };
    Light light;
    if (g.type == "point")
        light.type = LightType::kPoint;
    else if (g.type == "spot")
        light.type = LightType::kSpot;
    else if (g.type == "directional")
        light.type = LightType::kDirectional;
    else
        fail(place + ".type", "unknown light type '" + g.type + "'");
    if (g.color.size() == 3) light.color = Color(g.color[0], g.color[1], g.color[2]);
    if (!is_finite(light.color) || glm::any(glm::lessThan(light.color, Color(0.0f))))
        fail(place + ".color", "must be three non-negative numbers");
    if (!(g.intensity >= 0.0 && std::isfinite(g.intensity)))
        fail(place + ".intensity", "must not be negative");
    // DESIGN.md: C candela (or lux) import as I = C/π with inverse-square attenuation.
    light.intensity = float(g.intensity / glm::pi<double>());
    light.specular = light.color;
    light.attenuation = Vec3(0, 0, 1);
    if (!(g.range >= 0.0 && std::isfinite(g.range))) fail(place + ".range", "must not be negative");
    light.range = float(g.range);
    if (light.type == LightType::kSpot) {
        double inner = g.spot.innerConeAngle, outer = g.spot.outerConeAngle;
        if (!(inner >= 0.0 && inner < outer && outer <= glm::half_pi<double>()))
            fail(place + ".spot", "needs 0 <= innerConeAngle < outerConeAngle <= pi/2");
        light.inner_cone = float(inner);
        light.outer_cone = float(outer);
    }
    return light;
}

}  // namespace glint
