#include <fmt/core.h>

#include <exception>

#include "app/commands.h"
#include "core/error.h"

// Exit status: 0 success, 2 bad input (files, flags, values), 1 internal error.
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
    glint::add_walk_options(*walk, walk_args);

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

    try {
        if (render->parsed()) return glint::run_render(render_args);
        if (gen_level->parsed()) return glint::run_gen_level(gen_level_args);
        if (walk->parsed()) return glint::run_walk(walk_args);
        return glint::run_info(info_args);
    } catch (const glint::InputError& e) {
        fmt::print(stderr, "glint: error: {}\n", e.what());
        return 2;
    } catch (const std::bad_alloc&) {
        fmt::print(stderr, "glint: internal error: out of memory\n");
        return 1;
    } catch (const std::exception& e) {
        fmt::print(stderr, "glint: internal error: {}\n", e.what());
        return 1;
    }
}
