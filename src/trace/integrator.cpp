#include "trace/integrator.h"

#include "core/error.h"

namespace glint {

namespace {

struct NamedIntegrator {
    const char* name;
    IntegratorKind kind;
};

constexpr NamedIntegrator kIntegrators[] = {
    {"normals", IntegratorKind::kNormals},
    {"depth", IntegratorKind::kDepth},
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
    }
    return ImageContent::kRadiance;
}

Color integrate(IntegratorKind kind, const BruteForceIntersector& scene, const Ray& ray) {
    Hit hit;
    if (!scene.intersect(ray, hit)) return Color(0.0f);
    switch (kind) {
        case IntegratorKind::kNormals:
            return hit.shading_normal;
        case IntegratorKind::kDepth:
            return Color(hit.t * glm::length(ray.direction));
    }
    return Color(0.0f);
}

}  // namespace glint
