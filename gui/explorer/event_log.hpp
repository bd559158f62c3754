#pragma once
// The explorer's append-only event log, one line per event (ready, selection,
// VE panel, screenshots...): what the end-to-end tests read, and what users
// attach to reports. A path, "-" for standard output (the browser console in
// the web build), or empty for no log.
#include <cstdarg>
#include <cstdio>
#include <string>

namespace femxdem::explorer {

class EventLog {
 public:
  explicit EventLog(const std::string& path) {
    if (path == "-")
      f_ = stdout;
    else if (!path.empty())
      f_ = std::fopen(path.c_str(), "w");
  }
  ~EventLog() {
    if (f_ && f_ != stdout) std::fclose(f_);
  }
  EventLog(const EventLog&) = delete;
  EventLog& operator=(const EventLog&) = delete;
  // printf-style, one line; the format is checked at every call.
  __attribute__((format(printf, 2, 3))) void write(const char* fmt, ...) {
    if (!f_) return;
    char buf[512];
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(buf, sizeof buf, fmt, args);
    va_end(args);
    std::fprintf(f_, "%s\n", buf);
    std::fflush(f_);
  }

 private:
  std::FILE* f_ = nullptr;
};

}  // namespace femxdem::explorer
