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

// Multisampling's resolve is no normal, depth or occlusion: those views keep one sample, said once.
TEST(MethodLimits, MsaaOnASingleSampleViewIsNamed) {
    RenderSettings settings;
    settings.method = Method::kRaster;
    settings.msaa = 4;
    Diagnostics phong;
    report_method_limits(Scene{}, settings, phong);
    EXPECT_TRUE(phong.warnings.empty());
    settings.shading = RasterShading::kNormals;
    Diagnostics normals;
    report_method_limits(Scene{}, settings, normals);
    ASSERT_EQ(normals.warnings.size(), 1u);
    EXPECT_EQ(normals.warnings[0],
              "raster: the normals shading keeps one sample per pixel; msaa 4 is not used");
}

// Deferred shading keeps one surface per pixel and lights only the phong shading.
TEST(MethodLimits, DeferredShadingNamesWhatItDoesNotDo) {
    RenderSettings settings;
    settings.method = Method::kRaster;
    settings.pipeline = RasterPipeline::kDeferred;
    Diagnostics plain;
    report_method_limits(Scene{}, settings, plain);
    EXPECT_TRUE(plain.warnings.empty());
    settings.msaa = 8;
    Diagnostics msaa;
    report_method_limits(Scene{}, settings, msaa);
    ASSERT_EQ(msaa.warnings.size(), 1u);
    EXPECT_EQ(msaa.warnings[0],
              "raster: deferred shading keeps one surface per pixel; msaa 8 is not used (--spp "
              "supersamples it)");
    settings.msaa = 1;
    settings.shading = RasterShading::kGouraud;
    Diagnostics gouraud;
    report_method_limits(Scene{}, settings, gouraud);
    ASSERT_EQ(gouraud.warnings.size(), 1u);
    EXPECT_EQ(gouraud.warnings[0],
              "raster: the deferred pipeline lights the phong shading; the gouraud shading is "
              "drawn forward");
}

}  // namespace
}  // namespace glint
