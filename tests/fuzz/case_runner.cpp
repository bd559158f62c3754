// Runs the fuzz cases as child processes and judges each by the contract.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "fuzz.hpp"

extern char** environ;

namespace femxdem::fuzz {

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string shorter(const std::string& s, std::size_t n = 240) {
  return s.size() > n ? s.substr(0, n) + "..." : s;
}

// The contract of docs/reliability.md, for one finished case.
Verdict judge(const Case& c, int code, bool timed_out, const std::string& err) {
  Verdict v;
  v.code = code;
  auto broken = [&](const std::string& why) {
    v.ok = false;
    v.why = why;
    return v;
  };
  if (timed_out) return broken("no exit within the time limit (a hang?)");
  if (err.find("runtime error:") != std::string::npos ||
      err.find("AddressSanitizer") != std::string::npos ||
      err.find("LeakSanitizer") != std::string::npos)
    return broken("a sanitizer report");
  if (err.find("internal error") != std::string::npos)
    return broken("an exception femxdem does not know (\"internal error\")");
  if (code != 0 && code != 2 && code != 3) return broken("exit code " + std::to_string(code));
  if (c.must_exit >= 0 && code != c.must_exit)
    return broken("exit " + std::to_string(code) + ", this case must exit " +
                  std::to_string(c.must_exit));
  std::error_code sec;
  if (!c.must_stay.empty() && fs::symlink_status(c.must_stay, sec).type() != c.must_stay_type)
    return broken(c.must_stay.string() +
                  " was replaced (an output path that is not a regular file)");
  static const std::regex message(R"((^|\n)femxdem: (error|simulation failed|run failed): .+)");
  if (code != 0 && !std::regex_search(err, c.message.empty() ? message : std::regex(c.message)))
    return broken(c.message.empty() ? "no message on failure"
                                    : "no message matching /" + c.message + "/ on failure");
  std::error_code ec;
  if (code == 2 && !c.out_preexists && fs::exists(c.out, ec))
    return broken("exit 2 (bad input) created the output folder");
  // A run that failed before it wrote anything has no folder; one that
  // failed later leaves failed/ alone.
  if (code == 3 && !c.out_preexists && fs::exists(c.out, ec)) {
    std::vector<std::string> top;
    for (const auto& e : fs::directory_iterator(c.out, ec)) top.push_back(e.path().filename());
    if (top != std::vector<std::string>{"failed"} || !fs::exists(c.out / "failed" / "FAILED", ec))
      return broken("exit 3 left the output folder with more than failed/FAILED");
  }
  if (code == 0) {
    if (!c.expects.empty() && !fs::is_regular_file(c.out / c.expects, ec))
      return broken("exit 0 without " + c.expects);
    if (fs::exists(c.out / "INCOMPLETE", ec) || fs::exists(c.out / "failed", ec))
      return broken("exit 0 left INCOMPLETE or failed/");
  }
  return v;
}

pid_t spawn(const std::string& bin, const Case& c, const fs::path& log_dir) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  const std::string out = (log_dir / (std::to_string(c.id) + ".out")).string();
  const std::string err = (log_dir / (std::to_string(c.id) + ".err")).string();
  posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const std::string& program = c.program.empty() ? bin : c.program;
  std::vector<std::string> argv_s{program};
  argv_s.insert(argv_s.end(), c.args.begin(), c.args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, program.c_str(), &fa, nullptr, argv.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

}  // namespace

RunSummary run_cases(const std::string& bin, const std::vector<Case>& cases, int jobs,
                     double timeout_s, const fs::path& work) {
  using Clock = std::chrono::steady_clock;
  struct Running {
    pid_t pid;
    std::size_t index;
    Clock::time_point start;
    bool killed = false;
  };
  const fs::path logs = work / "logs";
  fs::create_directories(logs);
  RunSummary sum;
  std::vector<Running> running;
  std::size_t next = 0;
  auto finish = [&](const Running& r, int status) {
    const Case& c = cases[r.index];
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    const fs::path err_file = logs / (std::to_string(c.id) + ".err");
    const std::string err = slurp(err_file);
    const Verdict v = judge(c, code, r.killed, err);
    ++sum.cases;
    if (code >= 0 && code <= 3) ++sum.by_code[code];
    std::error_code ec;
    if (!v.ok) {
      ++sum.failures;
      std::printf("FAIL case %zu [%s] %s: %s\n  %s", c.id, c.family.c_str(),
                  shorter(c.mutation).c_str(), v.why.c_str(),
                  c.program.empty() ? "femxdem" : c.program.c_str());
      for (const auto& a : c.args) std::printf(" %s", a.c_str());
      std::printf("\n  exit %d, stderr: %s\n", code, shorter(err, 600).c_str());
      const fs::path keep = work / "failures" / std::to_string(c.id);
      fs::create_directories(keep, ec);
      fs::copy(err_file, keep / "stderr.txt", ec);
      if (fs::exists(c.out, ec)) fs::copy(c.out, keep / "out", fs::copy_options::recursive, ec);
    }
    fs::remove_all(c.out, ec);
    fs::remove(err_file, ec);
    fs::remove(logs / (std::to_string(c.id) + ".out"), ec);
    std::fflush(stdout);
  };
  while (next < cases.size() || !running.empty()) {
    while (next < cases.size() && static_cast<int>(running.size()) < jobs) {
      const pid_t pid = spawn(bin, cases[next], logs);
      if (pid < 0) {
        std::printf("FAIL case %zu: cannot start %s\n", cases[next].id, bin.c_str());
        ++sum.failures;
        ++next;
        continue;
      }
      running.push_back({pid, next++, Clock::now()});
    }
    int status = 0;
    const pid_t done = ::waitpid(-1, &status, WNOHANG);
    if (done > 0) {
      for (std::size_t k = 0; k < running.size(); ++k)
        if (running[k].pid == done) {
          finish(running[k], status);
          running.erase(running.begin() + static_cast<long>(k));
          break;
        }
      continue;
    }
    for (Running& r : running)
      if (!r.killed && std::chrono::duration<double>(Clock::now() - r.start).count() > timeout_s) {
        ::kill(r.pid, SIGKILL);
        r.killed = true;
      }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return sum;
}

}  // namespace femxdem::fuzz
