#include "render/inspector_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cstdarg>
#include <map>

namespace tether::render {

namespace {

void row(const char *label, const char *format, ...) IM_FMTARGS(2);
void row(const char *label, const char *format, ...) {
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    ImGui::TextDisabled("%s", label);
    ImGui::TableSetColumnIndex(1);
    va_list args;
    va_start(args, format);
    ImGui::TextWrappedV(format, args);
    va_end(args);
}

void counts(const char *label, const std::map<std::string, uint32_t> &by_kind) {
    if (by_kind.empty()) row(label, "none");
    for (const auto &[kind, n] : by_kind) {
        row(label, "%s %u", kind.c_str(), n);
        label = "";
    }
}

}  // namespace

void draw_inspector(const SceneInfo &info, const Stats &s, const SceneCapture &scene, const Rect &area) {
    const auto immovable = unsigned(std::count(scene.immovable.begin(), scene.immovable.end(), 1));
    ImGui::SetNextWindowPos(ImVec2(area.x0, area.y0), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(area.width(), area.height()), ImGuiCond_Always);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                   ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoSavedSettings;
    ImGui::Begin("Tether inspector", nullptr, flags);
    ImGui::TextWrapped("%s", info.name.c_str());
    ImGui::Separator();
    if (ImGui::BeginTable("stats", 2, ImGuiTableFlags_SizingFixedFit)) {
        // A given width, not one fitted to the last frame's text, which a
        // first frame would not know: the panel depends on this frame only.
        ImGui::TableSetupColumn("what", ImGuiTableColumnFlags_WidthFixed, ImGui::CalcTextSize("constraints").x);
        ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch);
        row("step", "%llu", (unsigned long long)s.steps);
        row("time", "%.3f s", scene.time);
        row("particles", "%u (%u immovable)", s.particles, immovable);
        counts("constraints", s.constraints);
        if (s.inert_constraints) row("", "%u inert", s.inert_constraints);
        counts("colliders", s.colliders);
        std::string plugins;
        for (const std::string &p : info.plugins) plugins += (plugins.empty() ? "" : ", ") + p;
        row("plugins", "%s", plugins.empty() ? "none" : plugins.c_str());
        if (info.ms_per_step) row("ms/step", "%.4g", *info.ms_per_step);
        else row("ms/step", "not measured");
        row("stretch", "rms %.4g", s.rms_stretch);
        row("", "max %.4g", s.max_stretch);
        row("energy", "kinetic %.5g J", s.kinetic_energy);
        row("", "potential %.5g J", s.potential_energy);
        row("", "total %.5g J", s.kinetic_energy + s.potential_energy);
        row("contacts", "%zu", s.contacts);
        if (s.contacts) row("", "deepest %.3g m", s.max_penetration);
        if (s.has_nan) row("NaN", "positions are not finite");
        ImGui::EndTable();
    }
    ImGui::End();
}

}  // namespace tether::render
