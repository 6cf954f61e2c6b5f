#include "render/headless_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <stdexcept>

#include "render/gl.hpp"

namespace igstudio {

namespace {

[[noreturn]] void fail(const std::string& what) {
    throw std::runtime_error(
        "igstudio: cannot create an off-screen OpenGL context: " + what + " (EGL error 0x" +
        [] {
            char text[16];
            std::snprintf(text, sizeof(text), "%04X", static_cast<unsigned>(eglGetError()));
            return std::string(text);
        }() +
        ")");
}

EGLDisplay surfacelessDisplay() {
    const auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (getPlatformDisplay == nullptr) {
        fail("eglGetPlatformDisplayEXT is missing");
    }
    EGLDisplay display =
        getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY) {
        fail("no surfaceless EGL display");
    }
    return display;
}

}  // namespace

HeadlessContext::HeadlessContext(GlApi api) {
    EGLDisplay display = surfacelessDisplay();
    EGLint major = 0;
    EGLint minor = 0;
    if (eglInitialize(display, &major, &minor) != EGL_TRUE) {
        fail("eglInitialize failed");
    }
    display_ = display;
    const bool es = api == GlApi::Es30;
    if (eglBindAPI(es ? EGL_OPENGL_ES_API : EGL_OPENGL_API) != EGL_TRUE) {
        fail(es ? "OpenGL ES is not available through EGL"
                : "desktop OpenGL is not available through EGL");
    }
    const EGLint configAttributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                       es ? EGL_OPENGL_ES3_BIT : EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configCount = 0;
    if (eglChooseConfig(display, configAttributes, &config, 1, &configCount) != EGL_TRUE ||
        configCount < 1) {
        fail(es ? "no EGL config for OpenGL ES 3" : "no EGL config for desktop OpenGL");
    }
    const EGLint desktopAttributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                        3,
                                        EGL_CONTEXT_MINOR_VERSION,
                                        3,
                                        EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                        EGL_NONE};
    const EGLint esAttributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0,
                                   EGL_NONE};
    EGLContext context =
        eglCreateContext(display, config, EGL_NO_CONTEXT, es ? esAttributes : desktopAttributes);
    if (context == EGL_NO_CONTEXT) {
        fail(es ? "no OpenGL ES 3.0 context" : "no OpenGL 3.3 core context");
    }
    context_ = context;
    if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context) != EGL_TRUE) {
        fail("the context cannot be made current without a surface");
    }
}

HeadlessContext::~HeadlessContext() {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != nullptr) {
        eglDestroyContext(display_, context_);
    }
    eglTerminate(display_);
}

std::string HeadlessContext::description() const {
    const auto text = [](GLenum name) {
        const auto* value = reinterpret_cast<const char*>(glGetString(name));
        return std::string(value != nullptr ? value : "?");
    };
    return text(GL_VERSION) + " on " + text(GL_RENDERER);
}

}  // namespace igstudio
