#include "window.hpp"

// GLFW must not pull in the legacy GL header: render/gl.hpp gives the core profile.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <vector>

#include "build_paths.hpp"
#include "debugger_ui.hpp"
#include "gw/image/rgba_image.hpp"
#include "gw/output_file.hpp"
#include "persistent_state.hpp"
#include "render/gl.hpp"
#include "render/read_pixels.hpp"
#include "state_report.hpp"
#include "ui_context.hpp"
#include "ui_probe.hpp"
#include "usage_error.hpp"

namespace gw::app {

namespace {

// Counts input events so that an idle window can sleep instead of redrawing at full speed
// (llvmpipe would keep a core busy otherwise). ImGui's backend chains to these callbacks.
int g_events = 0;
void count_cursor(GLFWwindow*, double, double) {
  ++g_events;
}
void count_button(GLFWwindow*, int, int, int) {
  ++g_events;
}
void count_scroll(GLFWwindow*, double, double) {
  ++g_events;
}
void count_key(GLFWwindow*, int, int, int, int) {
  ++g_events;
}
void count_char(GLFWwindow*, unsigned int) {
  ++g_events;
}
void count_size(GLFWwindow*, int, int) {
  ++g_events;
}

// GLFW's last complaint, reported as part of the one-line error when the window cannot open.
std::string g_glfw_error;
std::vector<std::string> g_dropped;
void on_drop(GLFWwindow*, int count, const char** paths) {
  for (int i = 0; i < count; ++i) g_dropped.emplace_back(paths[i]);
  ++g_events;
}

void glfw_error(int code, const char* text) {
  g_glfw_error = "GLFW error " + std::to_string(code) + ": " + text;
}

std::string settings_dir() {
  const char* home = std::getenv("HOME");
  const std::filesystem::path dir =
      std::filesystem::path(home && *home ? home : ".") / ".config" / "gwdebug";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  return dir.string();
}

// The back buffer as it was just drawn, written next to the working directory's other files.
void save_screenshot(int w, int h, const std::string& path) {
  glReadBuffer(GL_BACK);
  image::write_png(path, viewer::read_pixels(w, h));
}

std::string screenshot_name(const debug::Session& s) {
  char name[256];
  // The scene's name comes from its file: only letters, digits, '-', '_' and '.' reach a file name.
  std::string stem = s.scene().name.substr(0, 120);
  for (char& c : stem) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  }
  std::snprintf(name, sizeof name, "gwdebug-%s-frame%03zu.png", stem.c_str(), s.frame());
  return name;
}

// Scripted runs draw this many frames, like a snapshot's warm-up, before the picture is taken.
constexpr int kScriptedFrames = 3;

GLFWwindow* open_glfw_window(int width, int height, const std::string& title) {
  glfwSetErrorCallback(glfw_error);
  if (!glfwInit()) {
    throw std::runtime_error("cannot open a window (" + g_glfw_error +
                             "); set DISPLAY, or render headless with --snapshot");
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window) {
    glfwTerminate();
    throw std::runtime_error("cannot open a window with an OpenGL 3.3 core context (" +
                             g_glfw_error + ")");
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  glfwSetCursorPosCallback(window, count_cursor);
  glfwSetMouseButtonCallback(window, count_button);
  glfwSetScrollCallback(window, count_scroll);
  glfwSetKeyCallback(window, count_key);
  glfwSetCharCallback(window, count_char);
  glfwSetFramebufferSizeCallback(window, count_size);
  glfwSetDropCallback(window, on_drop);
  return window;
}

// The session and view at start: the options over what the last run remembered.
// Returns a message for the status line, or "".
std::string open_session(const ViewOptions& view, bool scripted, const std::string& state_path,
                         debug::Session& session, viewer::ViewState& v) {
  viewer::PersistentState remembered;
  std::string message;
  if (!scripted) {
    if (const auto text = viewer::read_persistent_state(state_path)) {
      remembered = viewer::from_json(*text);
      if (!remembered.readable) {
        // It is replaced on exit; keep the user's copy.
        try {
          message = "the unreadable window state was kept as " + move_aside(state_path);
        } catch (const std::exception& e) {
          message = e.what();
        }
      }
    }
  }
  v = remembered.view;
  view.open(session, v);
  // The last parameters come back only for the weight file they were used with.
  if (session.has_model() && remembered.model_path == v.model_path && !view.sets_parameters()) {
    if (const auto s = remembered.settings(session.default_settings())) session.set_settings(*s);
  }
  if (scripted) {
    v.deterministic = true;
    session.set_series_in_background(false);
  }
  return message;
}

// F1 toggles the help overlay (on the press).
class HelpKey {
 public:
  void poll(GLFWwindow* window, viewer::HostLink& host) {
    const bool down = glfwGetKey(window, GLFW_KEY_F1) == GLFW_PRESS;
    if (down && !was_down_) host.help_key = true;
    was_down_ = down;
  }

 private:
  bool was_down_ = false;
};

// F12 saves the window's picture (on the press, not while held).
class ScreenshotKey {
 public:
  void poll(GLFWwindow* window, const debug::Session& s, int w, int h, viewer::HostLink& host) {
    const bool down = glfwGetKey(window, GLFW_KEY_F12) == GLFW_PRESS;
    if (down && !was_down_) {
      try {
        const std::string name = screenshot_name(s);
        save_screenshot(w, h, name);
        host.status = "saved " + name;
        ++host.screenshots;
      } catch (const std::exception& e) {
        host.status = e.what();
      }
      std::cout << host.status << std::endl;
    }
    was_down_ = down;
  }

 private:
  bool was_down_ = false;
};

// Draws frames until the window closes; an idle window sleeps between input events.
void frame_loop(GLFWwindow* window, debug::Session& session, viewer::ViewState& v,
                viewer::UiContext& ui_context, const std::string& screenshot_and_exit,
                const std::string& first_status, const std::string& state_file) {
  const bool scripted = !screenshot_and_exit.empty();
  viewer::DebuggerUi ui(assets_dir());
  if (const std::string unknown = ui.unknown_panel(v.panels); !unknown.empty()) {
    throw UsageError("--panels",
                     "no panel named '" + unknown + "' (panels: " + ui.panel_ids() + ")");
  }
  viewer::HostLink host;
  host.status = first_status;
  ScreenshotKey f12;
  HelpKey f1;
  int scripted_frames = 0;
  auto last = std::chrono::steady_clock::now();
  int frames_to_draw = 3;  // ImGui needs a few frames after an input to settle
  long frames_drawn = 0;
  viewer::probe::enable(!state_file.empty());
  // A scripted test holds a key until the window has seen it, which on a loaded machine can be
  // longer than ImGui's repeat delay: under --state-file a held key is one press.
  if (!state_file.empty()) ImGui::GetIO().KeyRepeatDelay = 1e9f;
  while (!glfwWindowShouldClose(window)) {
    const int events_before = g_events;
    // A planner at work: keep drawing, so its "replanning… 23 ms" ticks and its answer shows.
    const bool planner_busy = session.has_external_planner() && session.external_planner()->busy();
    const bool animating =
        v.playing || session.series().running() || host.redraw_requested || planner_busy;
    host.redraw_requested = false;
    if (animating || frames_to_draw > 0) {
      glfwPollEvents();
    } else {
      glfwWaitEventsTimeout(0.5);
    }
    const bool input = g_events != events_before;
    frames_to_draw = input || animating ? 3 : std::max(frames_to_draw - 1, 0);
    const auto now = std::chrono::steady_clock::now();
    const double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    int fw = 0, fh = 0, ww = 0, wh = 0;
    glfwGetFramebufferSize(window, &fw, &fh);
    glfwGetWindowSize(window, &ww, &wh);
    const auto frame_start = std::chrono::steady_clock::now();
    host.dropped_files.insert(host.dropped_files.end(), g_dropped.begin(), g_dropped.end());
    g_dropped.clear();
    viewer::probe::begin_frame();
    ImGui_ImplGlfw_NewFrame();
    ui_context.begin_frame(static_cast<float>(ww), static_cast<float>(wh), static_cast<float>(dt));
    ui.draw(session, v, host, static_cast<float>(ww), static_cast<float>(wh), dt);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    ui_context.end_frame(fw, fh);
    // A scripted picture waits for the planner's answer (or its fault), as a snapshot does.
    if (scripted && !planner_busy && ++scripted_frames == kScriptedFrames) {
      save_screenshot(fw, fh, screenshot_and_exit);
      std::cout << "wrote " << screenshot_and_exit << " (" << fw << "x" << fh << ")" << std::endl;
      glfwSetWindowShouldClose(window, GLFW_TRUE);
    }
    f12.poll(window, session, fw, fh, host);
    f1.poll(window, host);
    ++frames_drawn;
    if (!state_file.empty()) {
      // Written whole and renamed into place: a test polling it never reads half a file.
      try {
        write_file_atomically(state_file,
                              viewer::state_report(session, v, host, frames_drawn).dump() + "\n");
      } catch (const std::exception& e) {
        host.status = e.what();
      }
    }
    if (host.quit_requested) glfwSetWindowShouldClose(window, GLFW_TRUE);
    glfwSwapBuffers(window);
    host.frame_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frame_start)
            .count();
  }
}

}  // namespace

int run_window(const ViewOptions& view, const std::string& screenshot_and_exit) {
  const bool scripted = !screenshot_and_exit.empty();
  const std::string state_path = settings_dir() + "/state.json";
  debug::Session session;
  viewer::ViewState v;
  const std::string first_status = open_session(view, scripted, state_path, session, v);
  v.state_dir = settings_dir();
  GLFWwindow* window =
      open_glfw_window(view.width(), view.height(), "gwdebug - " + session.scene().name);
  {
    // A high-density monitor (content scale 2 on a 4K screen) gets a UI to match.
    float content_scale = 1, unused = 1;
    glfwGetWindowContentScale(window, &content_scale, &unused);
    const float scale = view.ui_scale.value_or(std::clamp(content_scale, 0.5f, 4.0f));
    viewer::UiContext ui_context(scripted ? "" : settings_dir() + "/imgui.ini", scale);
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    frame_loop(window, session, v, ui_context, screenshot_and_exit, first_status, view.state_file);
    ImGui_ImplGlfw_Shutdown();
  }
  if (!scripted) {
    viewer::save_persistent_state(
        state_path,
        viewer::to_json(v, v.model_path, session.has_model() ? &session.settings() : nullptr));
  }
  glfwDestroyWindow(window);
  glfwTerminate();
  return 0;
}

}  // namespace gw::app
