#include "trace/integrator.h"

#include "core/error.h"
#include "trace/whitted.h"

namespace glint {

namespace {

struct NamedIntegrator {
    const char* name;
    IntegratorKind kind;
};

constexpr NamedIntegrator kIntegrators[] = {
    {"normals", IntegratorKind::kNormals},     {"depth", IntegratorKind::kDepth},
    {"raycast", IntegratorKind::kRaycast},     {"whitted", IntegratorKind::kWhitted},
    {"raster", IntegratorKind::kRaster},       {"path", IntegratorKind::kPath},
    {"light", IntegratorKind::kLight},         {"mlt", IntegratorKind::kMlt},
    {"radiosity", IntegratorKind::kRadiosity},
};

}  // namespace

std::string integrator_names() {
    std::string names;
    for (const auto& entry : kIntegrators)
        names += (names.empty() ? "" : ", ") + std::string(entry.name);
    return names;
}

IntegratorKind parse_integrator(const std::string& name, const std::string& file,
                                const std::string& place) {
    for (const auto& entry : kIntegrators)
        if (name == entry.name) return entry.kind;
    throw InputError(file, place,
                     "unknown integrator '" + name + "' (available: " + integrator_names() + ")");
}

ImageContent integrator_content(IntegratorKind kind) {
    switch (kind) {
        case IntegratorKind::kNormals:
            return ImageContent::kNormal;
        case IntegratorKind::kDepth:
            return ImageContent::kDepth;
        case IntegratorKind::kRaycast:
        case IntegratorKind::kWhitted:
        case IntegratorKind::kRaster:
        case IntegratorKind::kPath:
        case IntegratorKind::kLight:
        case IntegratorKind::kMlt:
        case IntegratorKind::kRadiosity:
            return ImageContent::kRadiance;
    }
    return ImageContent::kRadiance;
}

Color integrate(IntegratorKind kind, const RenderContext& context, const Ray& ray, Rng& rng) {
    switch (kind) {
        case IntegratorKind::kRaycast:
            return trace_raycast(context, ray, rng);
        case IntegratorKind::kWhitted:
            return trace_whitted(context, ray, 0, rng);
        case IntegratorKind::kRaster:
            return Color(0.0f);  // drawn by render_raster, never per ray
        case IntegratorKind::kPath:
        case IntegratorKind::kLight:
        case IntegratorKind::kMlt:
        case IntegratorKind::kRadiosity:
            return Color(0.0f);  // whole-image renderers of their own, never per ray
        case IntegratorKind::kNormals:
        case IntegratorKind::kDepth:
            break;
    }
    Hit hit;
    if (!context.accelerator.intersect(ray, hit)) return Color(0.0f);
    if (kind == IntegratorKind::kNormals) return hit.shading_normal;
    return Color(hit.t * glm::length(ray.direction));
}

}  // namespace glint
