find_package(OpenGL REQUIRED COMPONENTS OpenGL)
find_package(assimp REQUIRED)

add_library(gwviewer STATIC
  debugger_ui.cpp
  file_actions.cpp
  layout.cpp
  persistent_state.cpp
  theme.cpp
  ui_context.cpp
  render/camera.cpp
  render/colour.cpp
  render/geometry_batch.cpp
  render/mesh_library.cpp
  render/read_pixels.cpp
  render/render_target.cpp
  render/scene_renderer.cpp
  render/shader_program.cpp
  panels/attention_panel.cpp
  panels/bookmarks_panel.cpp
  panels/compare_panel.cpp
  panels/failure_finder_panel.cpp
  panels/file_dialog.cpp
  panels/importance_panel.cpp
  panels/inspector_panel.cpp
  panels/menu_bar.cpp
  panels/metrics_panel.cpp
  panels/panel_common.cpp
  panels/parameters_panel.cpp
  panels/scene_view_panel.cpp
  panels/timeline_panel.cpp
  panels/world_state_panel.cpp
)
target_include_directories(gwviewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} /usr/include/imgui)
# Debian's libimgui.a carries the GLFW and OpenGL 3 backends; its font code needs libstb.
target_link_libraries(gwviewer PUBLIC gwcore imgui stb OpenGL::OpenGL assimp::assimp ${CMAKE_DL_LIBS})
