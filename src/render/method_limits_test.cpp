#include "render/method_limits.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

// Glass in the rasterizer is named once (it is drawn opaque); other methods say nothing.
TEST(MethodLimits, RasterNamesTransmissiveMaterialsOnce) {
    Scene scene;
    for (const char* name : {"window", "bottle"}) {
        Material glass;
        glass.name = name;
        glass.transmission = 1.0f;
        scene.add_material(glass);
    }
    RenderSettings settings;
    settings.method = Method::kRaster;
    Diagnostics raster;
    report_method_limits(scene, settings, raster);
    ASSERT_EQ(raster.warnings.size(), 1u);
    EXPECT_NE(raster.warnings[0].find("'window' and 1 more"), std::string::npos);
    settings.method = Method::kPath;
    Diagnostics path;
    report_method_limits(scene, settings, path);
    EXPECT_TRUE(path.warnings.empty());
}

}  // namespace
}  // namespace glint
