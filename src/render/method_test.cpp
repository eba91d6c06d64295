#include "render/method.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "render/ray_methods.h"
#include "support/test_support.h"

namespace glint {
namespace {

TEST(MethodTable, RowsAreInEnumOrderWithUniqueNamesThatParseBack) {
    std::set<std::string> names;
    for (size_t i = 0; i < methods().size(); ++i) {
        const MethodInfo& m = methods()[i];
        EXPECT_EQ(size_t(m.method), i) << m.name;
        EXPECT_TRUE(names.insert(m.name).second) << m.name;
        EXPECT_EQ(parse_method(m.name, "", ""), m.method);
        EXPECT_NE(method_help().find(std::string(m.name) + ": " + m.summary), std::string::npos);
    }
}

// The one entry for camera-ray methods calls the row's integrator: a row must name one exactly
// when it uses that entry.
TEST(MethodTable, CameraRayMethodsNameTheirIntegrator) {
    for (const MethodInfo& m : methods())
        EXPECT_EQ(m.render == render_ray_integrator, m.camera_ray != nullptr) << m.name;
}

TEST(MethodTable, ErrorsListTheMethodsWithAProperty) {
    EXPECT_EQ(methods_where(&MethodInfo::culls), "raster");
    EXPECT_EQ(methods_where(&MethodInfo::progressive),
              "normals, depth, raycast, whitted, path, light and ao");
    std::string error = test::input_error_of([] { parse_method("bogus", "s.json", "/render"); });
    EXPECT_NE(error.find("s.json:/render: unknown integrator 'bogus' (available: normals, "),
              std::string::npos)
        << error;
}

}  // namespace
}  // namespace glint
