#include "render/frame_renderer.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

namespace tether::render {

FrameRenderer *FrameRenderer::get(std::string *error) {
    static std::string failure;
    static const std::unique_ptr<FrameRenderer> renderer = []() -> std::unique_ptr<FrameRenderer> {
        std::unique_ptr<GlContext> gl = GlContext::create(&failure);
        if (!gl) return nullptr;
        std::unique_ptr<FrameRenderer> r(new FrameRenderer(std::move(gl)));
        if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
            failure = "no OpenGL: ImGui's OpenGL3 renderer could not start";
            return nullptr;
        }
        return r;
    }();
    if (!renderer) *error = failure;
    return renderer.get();
}

FrameRenderer::FrameRenderer(std::unique_ptr<GlContext> gl) : gl_(std::move(gl)) {
    ImGui::CreateContext();
    ImGuiIO &io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini: a picture depends on the scene only
    io.LogFilename = nullptr;
    ImGui::StyleColorsDark();
}

FrameRenderer::~FrameRenderer() {
    if (ImGui::GetIO().BackendRendererUserData) ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext();
}

bool FrameRenderer::render(int width, int height, const std::function<void()> &draw, Image *out,
                           std::string *error) {
    if (!gl_->target(width, height, error)) return false;
    ImGuiIO &io = ImGui::GetIO();
    io.DisplaySize = ImVec2(float(width), float(height));
    io.DeltaTime = 1.0f / 60;
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    draw();
    ImGui::Render();
    const ImVec4 bg = ImGui::ColorConvertU32ToFloat4(kBackground);
    glClearColor(bg.x, bg.y, bg.z, bg.w);
    // Depth for every scene pass at once: each draws in a viewport of its own.
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    *out = gl_->read();
    return true;
}

}  // namespace tether::render
