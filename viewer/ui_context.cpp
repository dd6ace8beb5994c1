#include "ui_context.hpp"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <Eigen/Core>

#include <stdexcept>

#include "render/gl.hpp"
#include "theme.hpp"

namespace gw::viewer {

UiContext::UiContext(const std::string& ini_path, float scale) : ini_path_(ini_path) {
  // The UI's replans are small: Eigen's OpenMP team would spin between products on the cores the
  // software rasteriser draws with (a third of a UI frame on two cores). One thread each.
  Eigen::setNbThreads(1);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = ini_path_.empty() ? nullptr : ini_path_.c_str();
  apply_theme();
  if (scale != 1.0f) {
    // The built-in font rasterised at the scaled size (sharp, unlike FontGlobalScale).
    ImFontConfig font;
    font.SizePixels = 13.0f * scale;
    io.Fonts->AddFontDefault(&font);
    ImGui::GetStyle().ScaleAllSizes(scale);
  }
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    ImGui::DestroyContext();
    throw std::runtime_error("the ImGui OpenGL 3 renderer cannot start on this context");
  }
}

UiContext::~UiContext() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext();
}

void UiContext::begin_frame(float width, float height, float dt) {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(width, height);
  io.DeltaTime = dt > 0 ? dt : 1.0f / 60.0f;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
}

void UiContext::end_frame(int framebuffer_width, int framebuffer_height) {
  ImGui::Render();
  glViewport(0, 0, framebuffer_width, framebuffer_height);
  const ImVec4 bg = panel_background();
  glClearColor(bg.x, bg.y, bg.z, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace gw::viewer
