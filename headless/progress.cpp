#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace femxdem::cli {

Progress::Progress(std::string label, double start_fraction)
    : label_(std::move(label)),
      start_(std::chrono::steady_clock::now()),
      last_(start_),
      tty_(::isatty(2) != 0),
      start_fraction_(start_fraction) {}

void Progress::update(double fraction, const std::string& detail) {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (elapsed < 1.0) return;
  const double done = fraction - start_fraction_;
  const double left = done > 0 ? elapsed * (1.0 - fraction) / done : 0.0;
  if (tty_) {
    if (std::chrono::duration<double>(now - last_).count() < 0.2 && fraction < 1.0) return;
    last_ = now;
    const int width = 30, filled = static_cast<int>(fraction * width);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(width, '.');
    std::fprintf(stderr, "\r%s [%s] %3.0f%% %s  %.0fs elapsed, ~%.0fs left ", label_.c_str(),
                 bar.c_str(), 100 * fraction, detail.c_str(), elapsed, left);
    shown_ = true;
  } else {
    const int decile = static_cast<int>(fraction * 10);
    if (decile == last_decile_) return;
    last_decile_ = decile;
    std::fprintf(stderr, "%s %3.0f%% %s  %.0fs elapsed, ~%.0fs left\n", label_.c_str(),
                 100 * fraction, detail.c_str(), elapsed, left);
  }
}

void Progress::finish() {
  if (tty_ && shown_) std::fprintf(stderr, "\n");
}

}  // namespace femxdem::cli
