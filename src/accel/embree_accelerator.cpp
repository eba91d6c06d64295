#include "accel/embree_accelerator.h"

#include <cstring>
#include <stdexcept>

#include "accel/instance_intersect.h"
#include "accel/intersect.h"
#include "accel/surface.h"

namespace glint {

namespace {

using InstanceData = EmbreeAccelerator::InstanceData;

Ray ray_from_embree(RTCRayN* rays, unsigned n, unsigned i) {
    return Ray{
        Vec3(RTCRayN_org_x(rays, n, i), RTCRayN_org_y(rays, n, i), RTCRayN_org_z(rays, n, i)),
        Vec3(RTCRayN_dir_x(rays, n, i), RTCRayN_dir_y(rays, n, i), RTCRayN_dir_z(rays, n, i)),
        RTCRayN_tnear(rays, n, i), RTCRayN_tfar(rays, n, i)};
}

// Rejects the hits accepts_hit does not count (back faces of one-sided materials, alpha). Embree
// passes the ray in the instance's object space, so the test is the one glint's own traversal
// makes.
void hit_filter(const RTCFilterFunctionNArguments* args) {
    const auto* data = static_cast<const EmbreeAccelerator::FilterData*>(args->geometryUserPtr);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        uint32_t instance = (*data->instance_of_geometry)[RTCHitN_instID(args->hit, args->N, i, 0)];
        const Instance& inst = data->scene->instances[instance];
        const TriangleMesh& mesh = data->scene->meshes[inst.shape];
        ShapeHit hit;
        hit.primitive = RTCHitN_primID(args->hit, args->N, i);
        hit.uv = Vec2(RTCHitN_u(args->hit, args->N, i), RTCHitN_v(args->hit, args->N, i));
        const uint32_t* idx = &mesh.indices[3 * size_t(hit.primitive)];
        hit.geometric_normal = glm::cross(mesh.positions[idx[1]] - mesh.positions[idx[0]],
                                          mesh.positions[idx[2]] - mesh.positions[idx[0]]);
        if (!accepts_hit(*data->scene, inst, ray_from_embree(args->ray, args->N, i), hit))
            args->valid[i] = 0;
    }
}

void analytic_bounds(const RTCBoundsFunctionArguments* args) {
    const auto* data = static_cast<const InstanceData*>(args->geometryUserPtr);
    const Instance& inst = data->scene->instances[data->instance];
    Bounds3 b = inst.world_from_object.apply(data->scene->object_bounds(inst));
    if (inst.kind == ShapeKind::kPlane)
        b = {Vec3(-1e18f), Vec3(1e18f)};  // "infinite": Embree allows ±1.8e18
    *args->bounds_o = {b.min.x, b.min.y, b.min.z, 0.0f, b.max.x, b.max.y, b.max.z, 0.0f};
}

void analytic_intersect(const RTCIntersectFunctionNArguments* args) {
    const auto* data = static_cast<const InstanceData*>(args->geometryUserPtr);
    const Instance& inst = data->scene->instances[data->instance];
    RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, args->N);
    RTCHitN* hits = RTCRayHitN_HitN(args->rayhit, args->N);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        ShapeHit hit;
        if (!intersect_analytic(*data->scene, inst,
                                to_object_space(inst, ray_from_embree(rays, args->N, i)), hit))
            continue;
        RTCRayN_tfar(rays, args->N, i) = hit.t;
        RTCHitN_primID(hits, args->N, i) = 0;
        RTCHitN_geomID(hits, args->N, i) = args->geomID;
        RTCHitN_instID(hits, args->N, i, 0) = RTC_INVALID_GEOMETRY_ID;
        RTCHitN_u(hits, args->N, i) = hit.uv.x;
        RTCHitN_v(hits, args->N, i) = hit.uv.y;
    }
}

void analytic_occluded(const RTCOccludedFunctionNArguments* args) {
    const auto* data = static_cast<const InstanceData*>(args->geometryUserPtr);
    const Instance& inst = data->scene->instances[data->instance];
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        ShapeHit hit;
        if (intersect_analytic(*data->scene, inst,
                               to_object_space(inst, ray_from_embree(args->ray, args->N, i)), hit))
            RTCRayN_tfar(args->ray, args->N, i) = -kInfinity;  // Embree's "occluded" mark
    }
}

RTCRay to_embree(const Ray& ray) {
    RTCRay r{};
    r.org_x = ray.origin.x, r.org_y = ray.origin.y, r.org_z = ray.origin.z;
    r.dir_x = ray.direction.x, r.dir_y = ray.direction.y, r.dir_z = ray.direction.z;
    r.tnear = ray.t_min;
    r.tfar = ray.t_max;
    r.mask = 0xFFFFFFFFu;
    return r;
}

}  // namespace

EmbreeAccelerator::EmbreeAccelerator(const Scene& scene)
    : scene_(scene), filter_data_{&scene, &instance_of_geometry_} {
    bool any_filtered = false;
    for (const Material& m : scene.materials) any_filtered |= material_filters_hits(m);
    device_ = rtcNewDevice(nullptr);
    if (!device_) throw std::runtime_error("Embree: cannot create a device");
    top_ = rtcNewScene(device_);
    rtcSetSceneFlags(top_, RTC_SCENE_FLAG_ROBUST);  // watertight, as glint's own test
    instance_data_.resize(scene.instances.size());
    for (const TriangleMesh& mesh : scene.meshes) {
        RTCScene mesh_scene = rtcNewScene(device_);
        rtcSetSceneFlags(mesh_scene, RTC_SCENE_FLAG_ROBUST);
        if (mesh.triangle_count() > 0) {
            RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
            auto* vertices = static_cast<float*>(
                rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                        sizeof(Vec3), mesh.positions.size()));
            std::memcpy(vertices, mesh.positions.data(), mesh.positions.size() * sizeof(Vec3));
            auto* indices = static_cast<uint32_t*>(
                rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                        3 * sizeof(uint32_t), mesh.triangle_count()));
            std::memcpy(indices, mesh.indices.data(), mesh.indices.size() * sizeof(uint32_t));
            if (any_filtered) {
                rtcSetGeometryUserData(geometry, &filter_data_);
                rtcSetGeometryIntersectFilterFunction(geometry, hit_filter);
                rtcSetGeometryOccludedFilterFunction(geometry, hit_filter);
            }
            rtcCommitGeometry(geometry);
            rtcAttachGeometryByID(mesh_scene, geometry, 0);
            rtcReleaseGeometry(geometry);
        }
        rtcCommitScene(mesh_scene);
        mesh_scenes_.push_back(mesh_scene);
    }
    for (uint32_t i = 0; i < scene.instances.size(); ++i) {
        const Instance& inst = scene.instances[i];
        instance_data_[i] = {&scene, i};
        RTCGeometry geometry;
        if (inst.kind == ShapeKind::kMesh) {
            if (scene.meshes[inst.shape].triangle_count() == 0) continue;
            geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_INSTANCE);
            rtcSetGeometryInstancedScene(geometry, mesh_scenes_[inst.shape]);
            rtcSetGeometryTransform(geometry, 0, RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR,
                                    &inst.world_from_object.matrix[0][0]);
        } else {
            geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_USER);
            rtcSetGeometryUserPrimitiveCount(geometry, 1);
            rtcSetGeometryUserData(geometry, &instance_data_[i]);
            rtcSetGeometryBoundsFunction(geometry, analytic_bounds, nullptr);
            rtcSetGeometryIntersectFunction(geometry, analytic_intersect);
            rtcSetGeometryOccludedFunction(geometry, analytic_occluded);
        }
        rtcCommitGeometry(geometry);
        unsigned id = rtcAttachGeometry(top_, geometry);
        rtcReleaseGeometry(geometry);
        if (instance_of_geometry_.size() <= id) instance_of_geometry_.resize(id + 1, 0);
        instance_of_geometry_[id] = i;
    }
    rtcCommitScene(top_);
}

EmbreeAccelerator::~EmbreeAccelerator() {
    for (RTCScene s : mesh_scenes_) rtcReleaseScene(s);
    if (top_) rtcReleaseScene(top_);
    if (device_) rtcReleaseDevice(device_);
}

bool EmbreeAccelerator::intersect(const Ray& ray, Hit& hit) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rayhit{};
    rayhit.ray = to_embree(ray);
    rayhit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rayhit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(top_, &context, &rayhit);
    if (rayhit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
    bool via_instance = rayhit.hit.instID[0] != RTC_INVALID_GEOMETRY_ID;
    uint32_t index = instance_of_geometry_[via_instance ? rayhit.hit.instID[0] : rayhit.hit.geomID];
    const Instance& inst = scene_.instances[index];
    // Embree found the primitive and t; glint's own routine completes the hit record the same
    // way the other accelerators do.
    Ray object_ray = to_object_space(inst, ray);
    object_ray.t_max = kInfinity;
    ShapeHit shape_hit;
    if (inst.kind == ShapeKind::kMesh) {
        shape_hit.primitive = rayhit.hit.primID;
        const TriangleMesh& mesh = scene_.meshes[inst.shape];
        const uint32_t* idx = &mesh.indices[3 * size_t(shape_hit.primitive)];
        shape_hit.uv = Vec2(rayhit.hit.u, rayhit.hit.v);
        shape_hit.geometric_normal = glm::cross(mesh.positions[idx[1]] - mesh.positions[idx[0]],
                                                mesh.positions[idx[2]] - mesh.positions[idx[0]]);
    } else {
        intersect_analytic(scene_, inst, object_ray, shape_hit);
    }
    shape_hit.t = rayhit.ray.tfar;
    hit = make_world_hit(scene_, index, ray, shape_hit);
    return true;
}

bool EmbreeAccelerator::occluded(const Ray& ray) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay r = to_embree(ray);
    rtcOccluded1(top_, &context, &r);
    return r.tfar == -kInfinity;
}

}  // namespace glint
