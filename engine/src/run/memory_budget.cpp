#include "femxdem/run/memory_budget.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "femxdem/error.hpp"

namespace femxdem {

namespace {

void lower(MemoryLimit& m, std::uint64_t bytes, const std::string& source) {
  if (bytes > 0 && bytes < m.bytes) {
    m.bytes = bytes;
    m.source = source;
  }
}

void resource_limit(MemoryLimit& m, int resource, const char* name) {
  struct rlimit r {};
  if (getrlimit(resource, &r) == 0 && r.rlim_cur != RLIM_INFINITY)
    lower(m, static_cast<std::uint64_t>(r.rlim_cur), name);
}

// One number from a file ("max" and unreadable files give nothing).
std::uint64_t number_in(const std::string& path) {
  std::ifstream in(path);
  std::uint64_t v = 0;
  return in >> v ? v : 0;
}

// The cgroup (v2) of this process, from /proc/self/cgroup ("0::/path").
std::string cgroup_path() {
  std::ifstream in("/proc/self/cgroup");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("0::", 0) == 0) return line.substr(3);
  return "";
}

std::uint64_t meminfo_kb(const std::string& key) {
  std::ifstream in("/proc/meminfo");
  std::string k;
  std::uint64_t v = 0;
  std::string unit;
  while (in >> k >> v >> unit)
    if (k == key + ":") return v;
  return 0;
}

std::string gigabytes(std::uint64_t bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g GB", static_cast<double>(bytes) / 1e9);
  return buf;
}

}  // namespace

MemoryLimit memory_limit() {
  MemoryLimit m;
  resource_limit(m, RLIMIT_AS, "ulimit -v");
  resource_limit(m, RLIMIT_DATA, "ulimit -d");
  const std::string cg = cgroup_path();
  lower(m, number_in("/sys/fs/cgroup" + cg + "/memory.max"), "the cgroup's memory.max");
  if (cg != "/") lower(m, number_in("/sys/fs/cgroup/memory.max"), "the cgroup's memory.max");
  lower(m, number_in("/sys/fs/cgroup/memory/memory.limit_in_bytes"), "the cgroup's memory limit");
  lower(m, 1024 * (meminfo_kb("MemTotal") + meminfo_kb("SwapTotal")), "RAM + swap");
  return m;
}

void check_memory(std::uint64_t need, const std::string& what, const std::string& cure) {
  const MemoryLimit limit = memory_limit();
  if (need <= limit.bytes) return;
  throw InputError(what + " needs about " + gigabytes(need) + " of memory, more than the " +
                   gigabytes(limit.bytes) + " this process may use (" + limit.source + "); " +
                   cure);
}

}  // namespace femxdem
