#include "render/gl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace tether::render {

namespace {

std::string egl_error(const char *what) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", unsigned(eglGetError()));
    return std::string(what) + " (EGL error " + code + ")";
}

}  // namespace

std::unique_ptr<GlContext> GlContext::create(std::string *error) {
    std::unique_ptr<GlContext> gl(new GlContext);
    // No vendor library (Mesa's libegl-mesa0) means no display here, not a crash.
    EGLDisplay display = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY) {
        *error = "no OpenGL: EGL has no surfaceless display (Mesa's EGL, Debian package libegl-mesa0, is needed)";
        return nullptr;
    }
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) {
        *error = "no OpenGL: " + egl_error("EGL could not initialise the surfaceless display");
        return nullptr;
    }
    gl->display_ = display;
    const char *extensions = eglQueryString(display, EGL_EXTENSIONS);
    if (!extensions || !std::strstr(extensions, "EGL_KHR_surfaceless_context") || !eglBindAPI(EGL_OPENGL_API)) {
        *error = "no OpenGL: the EGL display offers no desktop OpenGL without a surface";
        return nullptr;
    }
    const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    EGLContext context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
    if (context == EGL_NO_CONTEXT) {
        *error = "no OpenGL: " + egl_error("could not create an OpenGL 3.3 core context (Mesa's llvmpipe, "
                                           "Debian package libgl1-mesa-dri, provides one)");
        return nullptr;
    }
    gl->context_ = context;
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
        *error = "no OpenGL: " + egl_error("could not make the OpenGL context current");
        return nullptr;
    }
    glGenFramebuffers(1, &gl->framebuffer_);
    glGenRenderbuffers(1, &gl->colour_);
    glGenRenderbuffers(1, &gl->depth_);
    return gl;
}

GlContext::~GlContext() {
    if (!display_) return;
    if (context_) {
        if (framebuffer_) {
            glDeleteRenderbuffers(1, &colour_);
            glDeleteRenderbuffers(1, &depth_);
            glDeleteFramebuffers(1, &framebuffer_);
        }
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display_, context_);
    }
    eglTerminate(display_);
}

bool GlContext::target(int width, int height, std::string *error) {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    if (width != width_ || height != height_) {
        glBindRenderbuffer(GL_RENDERBUFFER, colour_);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
        glBindRenderbuffer(GL_RENDERBUFFER, depth_);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
        width_ = width, height_ = height;
    }
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        *error = "OpenGL refused a " + std::to_string(width) + "x" + std::to_string(height) + " framebuffer";
        width_ = height_ = 0;
        return false;
    }
    glViewport(0, 0, width, height);
    return true;
}

Image GlContext::read() const {
    Image image{width_, height_, std::vector<uint8_t>(size_t(width_) * height_ * 4)};
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    // GL's first row is the bottom one.
    const size_t row = size_t(width_) * 4;
    for (int y = 0; y < height_ / 2; ++y)
        std::swap_ranges(image.rgba.begin() + y * row, image.rgba.begin() + (y + 1) * row,
                         image.rgba.begin() + (height_ - 1 - y) * row);
    return image;
}

}  // namespace tether::render
