#pragma once

#include <cstdint>
#include <vector>

#include "accel/accelerator.h"
#include "core/named_values.h"
#include "film/image_layers.h"
#include "scene/scene.h"
#include "trace/trace_settings.h"

namespace glint {

// Arbitrary output variables: what the ray methods can write besides their image, for
// denoisers and compositing (docs/aov.md). Albedo and normal are those of the first surface
// that is not a perfect mirror or clear glass (as denoisers expect), averaged over the pixel's
// samples; depth and position those of the first hit, averaged the same way; the ids those of
// the first hit at the pixel's centre (ids are not averaged). Variance is the render's own, per
// channel, of the pixel's mean (renderer.h: methods that render in passes).
enum class Aov : uint8_t {
    kAlbedo,
    kNormal,
    kDepth,
    kPosition,
    kObjectId,
    kMaterialId,
    kVariance,
};

inline constexpr NamedValue<Aov> kAovNames[] = {
    {"albedo", Aov::kAlbedo},     {"normal", Aov::kNormal},      {"depth", Aov::kDepth},
    {"position", Aov::kPosition}, {"object_id", Aov::kObjectId}, {"material_id", Aov::kMaterialId},
    {"variance", Aov::kVariance}};

inline constexpr uint32_t aov_bit(Aov aov) { return 1u << uint32_t(aov); }

// How many samples a pixel's geometric AOVs average: the render's (passes or mutations), up to
// this many.
inline constexpr int kMaxAovSamples = 64;

// The layers of `aovs` (a set of aov_bit) except variance, in the order of Aov, for the whole
// width × height image; pixels outside settings.region stay zero. Misses: zero albedo, normal,
// depth and position, id −1.
std::vector<ImageLayer> render_geometric_aovs(const Scene& scene, const Accelerator& accelerator,
                                              const TraceSettings& settings, uint32_t aovs);

}  // namespace glint
