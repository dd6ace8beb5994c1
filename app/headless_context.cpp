#include "headless_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <stdexcept>
#include <string>

#include "render/gl.hpp"

namespace gw::app {

namespace {

struct Attempt {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
};

Attempt try_display(EGLDisplay d) {
  Attempt a;
  EGLint major = 0, minor = 0;
  if (d == EGL_NO_DISPLAY || !eglInitialize(d, &major, &minor)) return a;
  const char* ext = eglQueryString(d, EGL_EXTENSIONS);
  if (!ext || std::string(ext).find("EGL_KHR_surfaceless_context") == std::string::npos) {
    eglTerminate(d);
    return a;
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    eglTerminate(d);
    return a;
  }
  const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                            3,
                            EGL_CONTEXT_MINOR_VERSION,
                            3,
                            EGL_CONTEXT_OPENGL_PROFILE_MASK,
                            EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                            EGL_NONE};
  EGLContext c = eglCreateContext(d, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
  if (c == EGL_NO_CONTEXT || !eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, c)) {
    if (c != EGL_NO_CONTEXT) eglDestroyContext(d, c);
    eglTerminate(d);
    return a;
  }
  a.display = d;
  a.context = c;
  return a;
}

}  // namespace

std::unique_ptr<HeadlessContext> HeadlessContext::create() {
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  auto query_devices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  if (!get_platform_display) {
    throw std::runtime_error(
        "no EGL display: this EGL has no eglGetPlatformDisplayEXT (install libegl1 and "
        "libegl-mesa0)");
  }
  Attempt a;
  std::string platform;
  if (query_devices) {
    EGLDeviceEXT devices[8];
    EGLint count = 0;
    if (query_devices(8, devices, &count)) {
      for (EGLint i = 0; i < count && a.display == EGL_NO_DISPLAY; ++i) {
        a = try_display(get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr));
        platform = "EGL device " + std::to_string(i);
      }
    }
  }
  if (a.display == EGL_NO_DISPLAY) {
    a = try_display(
        get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr));
    platform = "EGL surfaceless";
  }
  if (a.display == EGL_NO_DISPLAY) {
    throw std::runtime_error(
        "no EGL display: neither an EGL device nor Mesa's surfaceless platform gives an "
        "OpenGL 3.3 core context (install libegl-mesa0 and libgl1-mesa-dri)");
  }
  std::unique_ptr<HeadlessContext> ctx(new HeadlessContext);
  ctx->display_ = a.display;
  ctx->context_ = a.context;
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  ctx->description_ = platform + ", " + (renderer ? renderer : "unknown renderer");
  return ctx;
}

HeadlessContext::~HeadlessContext() {
  auto d = static_cast<EGLDisplay>(display_);
  eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(d, static_cast<EGLContext>(context_));
  eglTerminate(d);
}

}  // namespace gw::app
