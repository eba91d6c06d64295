#pragma once

#include <cstdint>
#include <vector>

#include "raster/shader.h"

namespace glint {

// Runs the vertex function at most once per index while the vertex stays in a small
// direct-mapped cache, as GPUs' post-transform caches do: shared vertices of meshes drawn in
// order are transformed about once, and meshes whose corners are all distinct pay only a tag
// check. Which vertices hit does not change any result.
template <Shader S>
class PostTransformCache {
  public:
    PostTransformCache(const S& shader, const std::vector<VertexInput>& vertices)
        : shader_(shader), vertices_(vertices) {
        for (Entry& e : entries_) e.index = kEmpty;
    }
    // The triangle's three corners. Corners whose indices differ but share an entry would
    // evict each other before set-up reads them; those are copied to `spill`.
    void corners(const uint32_t index[3], const ClipVertex* out[3], ClipVertex spill[3]) {
        bool collide = false;
        for (int a = 0; a < 3; ++a)
            for (int b = a + 1; b < 3; ++b)
                collide = collide || (index[a] != index[b] && index[a] % kSize == index[b] % kSize);
        for (int k = 0; k < 3; ++k) {
            out[k] = get(index[k]);
            if (collide) {
                spill[k] = *out[k];
                out[k] = &spill[k];
            }
        }
    }

  private:
    static constexpr uint32_t kSize = 256, kEmpty = ~uint32_t(0);
    const ClipVertex* get(uint32_t index) {
        Entry& e = entries_[index % kSize];
        if (e.index != index) {
            e.vertex = shader_.vertex(vertices_[index]);
            e.index = index;
        }
        return &e.vertex;
    }
    struct Entry {
        uint32_t index;
        ClipVertex vertex;
    };
    const S& shader_;
    const std::vector<VertexInput>& vertices_;
    Entry entries_[kSize];
};

}  // namespace glint
