#pragma once

#include <memory>
#include <string>

#include "accel/accelerator.h"
#include "raster/raster_renderer.h"
#include "scene/scene.h"

namespace glint::test {

// How the rasterizer's normals view of a frame compares with ray casting through the same
// pixel centres. A pixel where the two see different surfaces is an edge pixel when rays a hair
// (up to 1/32 pixel) beside the centre see a surface other than the centre's — an edge of what is
// visible runs within a hair of the centre, closer than the rasterizer's snapping of corners
// to 1/256 pixel and float depth can place it — and wrong otherwise: a crack, a hidden face
// showing through, a surface missing, in the middle of a surface.
struct SurfaceAgreement {
    int pixels = 0, differ = 0, edge = 0, wrong = 0;
    std::string first_wrong;  // " x,y raster (n) traced (n)" for the first few, for messages

    SurfaceAgreement& operator+=(const SurfaceAgreement& o) {
        pixels += o.pixels;
        differ += o.differ;
        edge += o.edge;
        wrong += o.wrong;
        first_wrong += o.first_wrong;
        return *this;
    }
};

// Rays against the triangles the rasterizer draws: the scene with its spheres replaced by their
// tessellation, the same surfaces down to the last facet.
class RasterSurfaceCheck {
  public:
    explicit RasterSurfaceCheck(const Scene& scene);
    // Renders `raster`'s normals view (every instance drawn) from `camera` and compares.
    SurfaceAgreement compare(RasterRenderer& raster, const Camera& camera, int width,
                             int height) const;

  private:
    Scene traced_;
    std::unique_ptr<Accelerator> accelerator_;
};

}  // namespace glint::test
