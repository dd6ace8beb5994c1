#include "window.hpp"

// GLFW must not pull in the legacy GL header: render/gl.hpp gives the core profile.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "debugger_ui.hpp"
#include "render/gl.hpp"
#include "ui_context.hpp"

namespace gw::app {

namespace {

void glfw_error(int code, const char* text) {
  std::cerr << "GLFW error " << code << ": " << text << "\n";
}

std::string settings_dir() {
  const char* home = std::getenv("HOME");
  const std::filesystem::path dir =
      std::filesystem::path(home && *home ? home : ".") / ".config" / "gwdebug";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  return dir.string();
}

}  // namespace

int run_window(const ViewOptions& view) {
  debug::Session session;
  viewer::ViewState v;
  view.open(session, v);

  glfwSetErrorCallback(glfw_error);
  if (!glfwInit()) {
    throw std::runtime_error(
        "cannot open a window: no display (set DISPLAY, or render headless with --snapshot)");
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  const std::string title = "gwdebug - " + session.scene().name;
  GLFWwindow* window =
      glfwCreateWindow(view.width(), view.height(), title.c_str(), nullptr, nullptr);
  if (!window) {
    glfwTerminate();
    throw std::runtime_error("cannot open a window with an OpenGL 3.3 core context");
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  {
    viewer::UiContext ui_context(settings_dir() + "/imgui.ini");
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    viewer::DebuggerUi ui;
    auto last = std::chrono::steady_clock::now();
    while (!glfwWindowShouldClose(window)) {
      glfwPollEvents();
      const auto now = std::chrono::steady_clock::now();
      const double dt = std::chrono::duration<double>(now - last).count();
      last = now;
      int fw = 0, fh = 0, ww = 0, wh = 0;
      glfwGetFramebufferSize(window, &fw, &fh);
      glfwGetWindowSize(window, &ww, &wh);
      ImGui_ImplGlfw_NewFrame();
      ui_context.begin_frame(static_cast<float>(ww), static_cast<float>(wh),
                             static_cast<float>(dt));
      ui.draw(session, v, static_cast<float>(ww), static_cast<float>(wh), dt);
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      ui_context.end_frame(fw, fh);
      glfwSwapBuffers(window);
    }
    ImGui_ImplGlfw_Shutdown();
  }
  glfwDestroyWindow(window);
  glfwTerminate();
  return 0;
}

}  // namespace gw::app
