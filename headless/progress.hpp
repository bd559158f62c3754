#pragma once
// Progress on stderr for runs longer than a second: a redrawn bar on a
// terminal, a line every 10 % otherwise (so CI logs stay short).
#include <chrono>
#include <string>

namespace femxdem::cli {

class Progress {
 public:
  // start_fraction: the part already done when this process began (a resumed
  // run), so that the time left is extrapolated from this process's own pace.
  explicit Progress(std::string label, double start_fraction = 0.0);
  void update(double fraction, const std::string& detail);
  void finish();

 private:
  std::string label_;
  std::chrono::steady_clock::time_point start_, last_;
  bool tty_ = false, shown_ = false;
  int last_decile_ = -1;
  double start_fraction_ = 0.0;
};

}  // namespace femxdem::cli
