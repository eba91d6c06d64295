#include <fmt/core.h>

#include <csignal>
#include <exception>

#include "app/commands.h"
#include "core/error.h"

// Exit status: 0 success, 2 bad input (files, flags, values, inputs too large for the memory),
// 1 internal error.
int main(int argc, char** argv) {
    CLI::App app{"glint: one scene model, several ways to turn it into pixels"};
    app.set_version_flag("--version", "glint " GLINT_VERSION);
    app.require_subcommand(1);

    glint::RenderArgs render_args;
    glint::InfoArgs info_args;
    CLI::App* render = app.add_subcommand("render", "Render a scene to an image");
    CLI::App* info = app.add_subcommand("info", "Print what a scene contains");
    glint::add_render_options(*render, render_args);
    glint::add_info_options(*info, info_args);
    glint::GenLevelArgs gen_level_args;
    glint::WalkArgs walk_args;
    CLI::App* gen_level =
        app.add_subcommand("gen-level", "Write a test level of rooms, portals and anti-portals");
    CLI::App* walk =
        app.add_subcommand("walk", "Move the camera along a level's path, culling every frame");
    glint::add_gen_level_options(*gen_level, gen_level_args);
    glint::GenZonesArgs gen_zones_args;
    CLI::App* gen_zones = app.add_subcommand(
        "gen-zones", "Find zones, portals and anti-portals for a level of plain geometry");
    glint::add_gen_zones_options(*gen_zones, gen_zones_args);
    glint::add_walk_options(*walk, walk_args);
    glint::MergeArgs merge_args;
    CLI::App* merge = app.add_subcommand(
        "merge", "Add up the parts of a render (glint render --part K/N) into its image");
    glint::add_merge_options(*merge, merge_args);
    glint::ViewArgs view_args;
    CLI::App* view = app.add_subcommand(
        "view", "Fly through a scene in a window, switching methods, culling and fog live");
    glint::add_view_options(*view, view_args);

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return 2;
    }

    // Past a file-size limit (ulimit -f) a write must fail with EFBIG and be reported, not
    // kill the process.
    std::signal(SIGXFSZ, SIG_IGN);
    const char* doing = render->parsed()      ? "rendering"
                        : gen_level->parsed() ? "generating the level"
                        : gen_zones->parsed() ? "finding the zones"
                        : walk->parsed()      ? "walking the level"
                        : merge->parsed()     ? "merging the parts"
                        : view->parsed()      ? "viewing the scene"
                                              : "reading the scene";
    try {
        if (render->parsed()) return glint::run_render(render_args);
        if (gen_level->parsed()) return glint::run_gen_level(gen_level_args);
        if (gen_zones->parsed()) return glint::run_gen_zones(gen_zones_args);
        if (walk->parsed()) return glint::run_walk(walk_args);
        if (merge->parsed()) return glint::run_merge(merge_args);
        if (view->parsed()) return glint::run_view(view_args);
        return glint::run_info(info_args);
    } catch (const glint::InputError& e) {
        fmt::print(stderr, "glint: error: {}\n", e.what());
        return 2;
    } catch (const std::bad_alloc&) {
        // Too large an input for this machine (or its ulimit): the user's to change.
        fmt::print(stderr, "glint: error: out of memory while {}\n", doing);
        return 2;
    } catch (const std::exception& e) {
        fmt::print(stderr, "glint: internal error: {}\n", e.what());
        return 1;
    }
}
