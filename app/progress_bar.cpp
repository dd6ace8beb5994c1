#include "progress_bar.hpp"

#include <algorithm>
#include <cstdio>

#include "gw/load_error.hpp"

namespace gw::app {

void ProgressBar::update(double fraction, const std::string& label) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  drawn_ = true;
  fraction = std::clamp(fraction, 0.0, 1.0);
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(fraction * kWidth);
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double left = fraction > 0.01 ? elapsed / fraction * (1 - fraction) : 0;
  char time[64];
  std::snprintf(time, sizeof time, "%3.0f%%  %d:%02d left", 100 * fraction,
                static_cast<int>(left) / 60, static_cast<int>(left) % 60);
  out_ << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
       << std::string(static_cast<std::size_t>(kWidth - filled), '.') << "] " << time << "  "
       << printable(label, 40) << "\033[K" << std::flush;
}

void ProgressBar::finish() {
  if (enabled_ && drawn_) out_ << "\r\033[K" << std::flush;
}

}  // namespace gw::app
