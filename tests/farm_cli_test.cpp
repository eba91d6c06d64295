#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/cli_run.h"
#include "support/test_support.h"

// `glint render --part K/N` and `glint merge` end to end: any cut, any order, the image of one
// render; what merge refuses, by name.

namespace glint {
namespace {

using test::quote;
using test::read_bytes;
using test::run_glint;

struct Job {
    std::string integrator = "path";
    int spp = 7, seed = 2, width = 40;
    operator std::string() const {
        return "render --integrator " + integrator + " --width " + std::to_string(width) +
               " --height 30 --spp " + std::to_string(spp) + " --seed " + std::to_string(seed) +
               " --exposure 1 -q";
    }
};
const std::string kJob = Job{};

void expect_refused(const test::CliResult& r, const std::string& expected) {
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
}

class FarmCli : public ::testing::Test {
  protected:
    std::string path(const std::string& name) const { return (dir.path() / name).string(); }
    // Renders part k/n of `job` to part-k-n.glintfilm and returns its name.
    std::string part(int k, int n, const std::string& job = kJob) const {
        const std::string out =
            path("part-" + std::to_string(k) + "-" + std::to_string(n) + ".glintfilm");
        const test::CliResult r = run_glint(job + " --part " + std::to_string(k) + "/" +
                                            std::to_string(n) + " -o " + quote(out));
        EXPECT_EQ(r.status, 0) << r.output;
        return out;
    }
    test::TempDir dir;
};

TEST_F(FarmCli, PartsMergedInAnyOrderAreTheRender) {
    ASSERT_EQ(run_glint(kJob + " -o " + quote(path("one.pfm"))).status, 0);
    ASSERT_EQ(run_glint(kJob + " -o " + quote(path("one.png"))).status, 0);
    for (int n : {1, 2, 3, 7}) {
        SCOPED_TRACE(n);
        std::string films;
        for (int k = n - 1; k >= 0; --k) films += " " + quote(part(k, n));  // last part first
        for (const char* image : {"merged.pfm", "merged.png"}) {
            const test::CliResult r = run_glint("merge" + films + " -q -o " + quote(path(image)));
            ASSERT_EQ(r.status, 0) << r.output;
        }
        // The PNG too: the job's exposure travels with its parts.
        EXPECT_EQ(read_bytes(path("merged.pfm")), read_bytes(path("one.pfm")));
        EXPECT_EQ(read_bytes(path("merged.png")), read_bytes(path("one.png")));
    }
}

TEST_F(FarmCli, MergeNamesWhatIsMissingRepeatedOrFromAnotherJob) {
    const std::string p0 = part(0, 3), p1 = part(1, 3), p2 = part(2, 3);
    const std::string out = " -o " + quote(path("out.pfm"));
    expect_refused(run_glint("merge " + quote(p0) + " " + quote(p2) + out),
                   "missing part 1/3: passes 1, 4 of 7");
    expect_refused(run_glint("merge " + quote(p0) + " " + quote(p1) + " " + quote(p0) + out),
                   "a part given twice");
    for (const Job& other : {Job{.seed = 3}, Job{.width = 41}, Job{.integrator = "light"}}) {
        const std::string foreign = path("foreign.glintfilm");
        ASSERT_EQ(run_glint(std::string(other) + " --part 2/3 -o " + quote(foreign)).status, 0);
        expect_refused(
            run_glint("merge " + quote(p0) + " " + quote(p1) + " " + quote(foreign) + out),
            "foreign.glintfilm: is a part of");
    }
    // Another spp: its passes leave a gap (or overlap) in this job's.
    const std::string longer = path("longer.glintfilm");
    ASSERT_EQ(run_glint(std::string(Job{.spp = 9}) + " --part 2/3 -o " + quote(longer)).status, 0);
    expect_refused(run_glint("merge " + quote(p0) + " " + quote(p1) + " " + quote(longer) + out),
                   "lack passes 7 of 9 (the parts come from jobs of 7 and 9 passes)");
    const std::string junk = dir.file("junk.glintfilm", "not a film");
    expect_refused(run_glint("merge " + quote(junk) + out), "not a glint film");
    std::filesystem::resize_file(p1, std::filesystem::file_size(p1) - 3);
    expect_refused(run_glint("merge " + quote(p0) + " " + quote(p1) + " " + quote(p2) + out),
                   "part-1-3.glintfilm: damaged film");
    EXPECT_FALSE(std::filesystem::exists(path("out.pfm")));
}

TEST_F(FarmCli, PartFlagsAreChecked) {
    expect_refused(run_glint(kJob + " --part 3/3 -o " + quote(path("p.glintfilm"))), "0 ≤ K < N");
    expect_refused(run_glint(kJob + " --part 1/x -o " + quote(path("p.glintfilm"))), "K/N");
    expect_refused(run_glint(kJob + " --part 0/2 -o " + quote(path("p.exr"))), ".glintfilm");
    expect_refused(run_glint(kJob + " --first-pass 2 -o " + quote(path("p.exr"))), "needs --part");
    expect_refused(run_glint(kJob + " --part 0/2 --first-pass 7 -o " + quote(path("p.glintfilm"))),
                   "past the job's 7 passes");
    expect_refused(run_glint(kJob + " --part 0/2 --stats-json " + quote(path("s.json")) + " -o " +
                             quote(path("p.glintfilm"))),
                   "--stats-json: not with --part");
    expect_refused(run_glint(kJob + " --mpi --preview-every 1 -o " + quote(path("p.exr"))),
                   "--preview-every: not with --mpi");
}

// A finished render, merged into one film, is extended by a later job's passes 7..10.
TEST_F(FarmCli, AMergedRenderIsExtendedByMorePassesLater) {
    const std::string all = path("all.glintfilm");
    ASSERT_EQ(
        run_glint("merge " + quote(part(0, 2)) + " " + quote(part(1, 2)) + " -q -o " + quote(all))
            .status,
        0);
    const std::string more = std::string(Job{.spp = 11}) + " --first-pass 7";
    std::string films = quote(all);
    for (int k = 0; k < 3; ++k) films += " " + quote(part(k, 3, more));
    ASSERT_EQ(run_glint("merge " + films + " -q -o " + quote(path("extended.pfm"))).status, 0);
    ASSERT_EQ(run_glint(std::string(Job{.spp = 11}) + " -o " + quote(path("eleven.pfm"))).status,
              0);
    EXPECT_EQ(read_bytes(path("extended.pfm")), read_bytes(path("eleven.pfm")));
}

// A merge tree: films of some parts merged into films, and those merged into the image.
TEST_F(FarmCli, MergedFilmsOfSomePartsMergeLikeTheParts) {
    ASSERT_EQ(run_glint(kJob + " -o " + quote(path("one.pfm"))).status, 0);
    const std::string left = path("left.glintfilm"), right = path("right.glintfilm");
    ASSERT_EQ(
        run_glint("merge " + quote(part(0, 4)) + " " + quote(part(3, 4)) + " -q -o " + quote(left))
            .status,
        0);
    ASSERT_EQ(
        run_glint("merge " + quote(part(1, 4)) + " " + quote(part(2, 4)) + " -q -o " + quote(right))
            .status,
        0);
    expect_refused(run_glint("merge " + quote(left) + " -o " + quote(path("half.pfm"))),
                   "the parts lack passes 1..2, 5..6 of 7");
    ASSERT_EQ(
        run_glint("merge " + quote(right) + " " + quote(left) + " -q -o " + quote(path("tree.pfm")))
            .status,
        0);
    EXPECT_EQ(read_bytes(path("tree.pfm")), read_bytes(path("one.pfm")));
}

TEST_F(FarmCli, WalkPartsWriteOnlyTheirFramesAsOneWalkWould) {
    const std::string level = path("level.json");
    ASSERT_EQ(run_glint("gen-level --rooms 3 -o " + quote(level)).status, 0);
    const std::string walk = "walk " + quote(level) + " --frames 7 --width 40 --height 24 -q -o ";
    ASSERT_EQ(run_glint(walk + quote(path("one/%02d.png"))).status, 0);
    ASSERT_EQ(run_glint(walk + quote(path("part/%02d.png")) + " --part 1/3").status, 0);
    for (int f = 0; f < 7; ++f) {
        const std::string name = (f < 10 ? "0" : "") + std::to_string(f) + ".png";
        EXPECT_EQ(std::filesystem::exists(path("part/" + name)), f % 3 == 1) << f;
        if (f % 3 == 1) {
            EXPECT_EQ(read_bytes(path("part/" + name)), read_bytes(path("one/" + name)));
        }
    }
    expect_refused(run_glint(walk + quote(path("x/%02d.png")) + " --part 0/2 --stats-json " +
                             quote(path("s.json"))),
                   "--stats-json");
}

}  // namespace
}  // namespace glint
