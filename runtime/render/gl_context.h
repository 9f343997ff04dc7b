#pragma once
// An OpenGL 3.3 core context with no window, no display and no GPU: EGL on
// Mesa's surfaceless platform (llvmpipe renders on the CPU), drawing into a
// framebuffer object (colour and depth) that is read back with glReadPixels.
#include "render/image.h"

#include <memory>
#include <string>

namespace tether::render {

class GlContext {
public:
    // nullptr with *error saying what is missing when there is no such context.
    static std::unique_ptr<GlContext> create(std::string *error);
    ~GlContext();
    GlContext(const GlContext &) = delete;
    GlContext &operator=(const GlContext &) = delete;

    // Makes the framebuffer width × height (reallocated only when the size
    // changes) the target of drawing; false with *error when GL refuses it.
    bool target(int width, int height, std::string *error);
    // The target's pixels, top row first.
    Image read() const;

private:
    GlContext() = default;
    void *display_ = nullptr;  // EGLDisplay
    void *context_ = nullptr;  // EGLContext
    unsigned framebuffer_ = 0, colour_ = 0, depth_ = 0;
    int width_ = 0, height_ = 0;
};

}  // namespace tether::render
