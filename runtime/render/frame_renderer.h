#pragma once
// One ImGui frame made into pixels: the GL context, an ImGui context and
// ImGui's OpenGL3 backend, made once per process on the first picture and
// reused, so a picture costs drawing, not start-up.
#include "render/gl_context.h"
#include "render/image.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace tether::render {

// What is behind everything drawn, as TETHER_RGBA packs it.
inline constexpr uint32_t kBackground = 0xff261e1cu;  // (28, 30, 38)

class FrameRenderer {
public:
    // The process's renderer; nullptr with *error (the same every call) when
    // there is no OpenGL.
    static FrameRenderer *get(std::string *error);
    ~FrameRenderer();

    // Calls draw() inside an ImGui frame of width × height pixels and renders
    // it over the background; false with *error when GL refuses the size.
    bool render(int width, int height, const std::function<void()> &draw, Image *out, std::string *error);

private:
    explicit FrameRenderer(std::unique_ptr<GlContext> gl);
    std::unique_ptr<GlContext> gl_;
};

}  // namespace tether::render
