#include "viewer/viewer_panel.h"

#include <imgui.h>

#include "render/method.h"

namespace glint {

namespace {

void stage_line(const char* name, const CullStageStats& s) {
    ImGui::Text("  %-9s %7llu objects, %9llu triangles", name,
                static_cast<unsigned long long>(s.objects_culled),
                static_cast<unsigned long long>(s.triangles_culled));
}

}  // namespace

void draw_panel(const ViewerSession& session, const LoopTiming& timing) {
    const ViewState& state = session.state();
    if (!state.panel) return;
    const RenderSettings& settings = session.settings();
    const ViewFrame& frame = session.last_frame();
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_Once);
    ImGui::SetNextWindowBgAlpha(0.75f);
    ImGui::Begin("glint view", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::Text("%s  %dx%d (scale %.2f)", state.view_mode().name, settings.width, settings.height,
                double(kResolutionScales[state.scale_step]));
    ImGui::Text("%.1f fps  frame %.2f ms  render %.2f ms  present %.2f ms", timing.fps,
                timing.frame_ms, frame.render_ms, timing.present_ms);
    if (method_info(settings.method).samples == SampleCount::kPasses)
        ImGui::Text("spp %u / %d%s", frame.passes, state.spp, frame.converged ? " (done)" : "");
    else if (frame.passes > 0)  // a supersampled raster view
        ImGui::Text("supersamples %u / %d%s", frame.passes, settings.samples_per_pixel,
                    frame.converged ? " (done)" : "");
    const Vec3 eye = session.scene().camera.eye();
    ImGui::Text("eye %.3f, %.3f, %.3f  speed %.2f/s%s%s", double(eye.x), double(eye.y),
                double(eye.z), double(session.speed()), state.walk ? "  walk" : "",
                state.playing ? "  playing the path" : "");
    const FogSettings& fog = session.scene().fog;
    ImGui::Text("fog %s (%s)", fog.enabled() ? "on" : "off",
                name_of(kFogEvaluationNames, state.fog_evaluation));
    if (frame.cull) {
        const CullStats& c = *frame.cull;
        ImGui::Separator();
        ImGui::Text("culling %s%s", name_of(kCullLevelNames, settings.cull),
                    c.camera_in_zone ? "" : "  (eye in no zone)");
        ImGui::Text("drawn %llu objects, %llu triangles",
                    static_cast<unsigned long long>(c.objects_drawn),
                    static_cast<unsigned long long>(c.triangles_drawn));
        ImGui::Text("zones visited %u  portals traversed %u  occluders used %u", c.zones_visited,
                    c.portals_traversed, c.occluders_used);
        ImGui::Text("occlusion buffer: %u occluders, %llu texels", c.depth_occluders,
                    static_cast<unsigned long long>(c.depth_texels));
        ImGui::Text("culled by stage:");
        stage_line("frustum", c.frustum);
        stage_line("portals", c.portals);
        stage_line("occluders", c.occluders);
        stage_line("depth", c.depth);
        stage_line("fog", c.fog);
        ImGui::Text("culling took %.3f ms", c.milliseconds);
    }
    if (ImGui::CollapsingHeader("keys"))
        for (const KeyBinding& k : key_bindings()) ImGui::Text("%-12s %s", k.keys, k.action);
    ImGui::End();
}

}  // namespace glint
