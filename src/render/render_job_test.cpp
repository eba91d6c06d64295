#include "render/render_job.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>

#include "core/thread_limit.h"
#include "render/method.h"
#include "render/renderer.h"
#include "support/test_support.h"

// A job cut into parts (a farm's) adds up to the uncut render bit for bit, for every method,
// every cut and any order of the parts; parts of other jobs are refused.

namespace glint {
namespace {

test::SceneJob room(const std::string& integrator) {
    test::SceneJob job = test::scene_from_json(R"({
        "render": {"width": 24, "height": 37, "spp": 9, "max_depth": 4, "seed": 11,
                   "mlt": {"bootstrap_samples": 2000, "chains": 37}},
        "camera": {"eye": [0, 1, 3], "look_at": [0, 0.8, 0], "fov": 60},
        "materials": {"light": {"emission": [4, 4, 4]}, "glass": {"transmission": 1, "ior": 1.5},
                      "red": {"base_color": [0.8, 0.1, 0.1]}},
        "lights": [{"type": "point", "position": [1, 1.5, 1], "intensity": 3}],
        "objects": [
            {"type": "polygon", "material": "red", "vertices": [[-2, 0, 2], [2, 0, 2], [2, 0, -2], [-2, 0, -2]]},
            {"type": "polygon", "material": "light", "vertices": [[-1, 2, -1], [1, 2, -1], [1, 2, 1], [-1, 2, 1]]},
            {"type": "sphere", "center": [0, 0.5, 0], "radius": 0.5, "material": "glass"}]})");
    job.settings.method = parse_method(integrator, "", "");
    if (job.settings.method == Method::kMlt) job.settings.samples_per_pixel = 3;
    return job;
}

PartialFilm render_part(const test::SceneJob& job, PartSpec spec) {
    PartialFilm film = start_film(job, job.settings, {});
    RenderStatus status;
    render_shares(job, job.settings, part_shares(job.settings, spec), film, nullptr, {}, status);
    EXPECT_TRUE(status.complete);
    return film;
}

bool same_pixels(const Image& a, const Image& b) {
    return a.pixels.size() == b.pixels.size() &&
           std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(Color)) == 0;
}

TEST(RenderJobs, PartsInAnyOrderAddUpToTheUncutRenderForEveryMethod) {
    std::mt19937 shuffle(3);
    for (const MethodInfo& method : methods()) {
        SCOPED_TRACE(method.name);
        const test::SceneJob job = room(method.name);
        const Image whole = render(job, job.settings);
        for (uint32_t parts : {1u, 2u, 3u, 7u}) {
            std::vector<PartialFilm> films;
            for (uint32_t k = 0; k < parts; ++k) {
                ThreadLimit threads(1 + int(k % 2));  // the cut, not the threads, fixes the bits
                films.push_back(render_part(job, {k, parts, 0}));
            }
            std::shuffle(films.begin(), films.end(), shuffle);
            PartialFilm all = films[0];
            for (size_t i = 1; i < films.size(); ++i) all.add(films[i], "part");
            EXPECT_TRUE(all.missing(0).empty());
            EXPECT_TRUE(same_pixels(all.image(), whole)) << parts << " parts";
        }
    }
}

// A finished 9-pass render extended by parts of passes 9..13 is the 14-pass render.
TEST(RenderJobs, AFinishedRenderExtendedByMorePassesIsTheLongerRender) {
    test::SceneJob job = room("path");
    PartialFilm all = render_part(job, {0, 1, 0});
    job.settings.samples_per_pixel = 14;
    for (uint32_t k = 0; k < 2; ++k) all.add(render_part(job, {k, 2, 9}), "extension");
    EXPECT_TRUE(all.missing(0).empty());
    EXPECT_TRUE(same_pixels(all.image(), render(job, job.settings)));
}

TEST(RenderJobs, PartsOfOtherJobsAreRefused) {
    const test::SceneJob job = room("path");
    const PartialFilm part = render_part(job, {0, 2, 0});
    auto refusal = [&](const test::SceneJob& other) {
        PartialFilm film = render_part(other, {1, 2, 0});
        return test::input_error_of([&] { film.add(part, "p0.glintfilm"); });
    };
    test::SceneJob other = job;
    other.settings.seed = 12;
    EXPECT_NE(refusal(other).find("another job"), std::string::npos);
    other = job;
    other.materials[1].emission = Color(5.0f);
    EXPECT_NE(refusal(other).find("another job"), std::string::npos);
    other = job;
    other.settings.width = 25;
    EXPECT_NE(refusal(other).find("another job"), std::string::npos);
    // Another spp is another job's passes: the parts leave a gap or overlap.
    other = job;
    other.settings.samples_per_pixel = 12;
    PartialFilm longer = render_part(other, {1, 2, 0});
    longer.add(part, "p0.glintfilm");
    EXPECT_EQ(longer.missing(0).describe(), "10");
    // Metropolis parts of another mutation count are another job.
    test::SceneJob mlt = room("mlt");
    PartialFilm lanes = render_part(mlt, {0, 2, 0});
    mlt.settings.samples_per_pixel = 4;
    EXPECT_NE(test::input_error_of([&] {
                  render_part(mlt, {1, 2, 0}).add(lanes, "m");
              }).find("another job"),
              std::string::npos);
}

TEST(RenderJobs, PartNumbersAndFirstPassesAreChecked) {
    const test::SceneJob job = room("raycast");
    for (PartSpec bad : {PartSpec{2, 2, 0}, PartSpec{0, 0, 0}, PartSpec{0, 1, 9}})
        EXPECT_FALSE(test::input_error_of([&] { part_shares(job.settings, bad); }).empty());
    EXPECT_NE(test::input_error_of([&] {
                  part_shares(room("raster").settings, {0, 1, 1});
              }).find("passes"),
              std::string::npos);
    EXPECT_EQ(part_shares(job.settings, {1, 4, 2}).describe(), "3, 7");
}

}  // namespace
}  // namespace glint
