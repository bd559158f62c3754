#include "femxdem/io/video.hpp"

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#if !defined(__EMSCRIPTEN__)
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
extern char** environ;
#endif

namespace femxdem::io {

namespace {

std::vector<std::string> video_args(const std::string& pattern, const std::string& video) {
  return {"-nostdin",      "-n",         "-loglevel",
          "error",         "-framerate", std::to_string(kVideoFps),
          "-start_number", "1",          "-i",
          pattern,         "-vf",        "pad=ceil(iw/2)*2:ceil(ih/2)*2",
          "-pix_fmt",      "yuv420p",    video};
}

}  // namespace

std::string find_ffmpeg() {
#if defined(__EMSCRIPTEN__)
  return "";
#else
  const char* path = std::getenv("PATH");
  if (!path) return "";
  std::string dirs = path;
  for (std::size_t at = 0; at <= dirs.size();) {
    const std::size_t end = std::min(dirs.find(':', at), dirs.size());
    const std::string dir = end > at ? dirs.substr(at, end - at) : ".";
    const std::string exe = (std::filesystem::path(dir) / "ffmpeg").string();
    std::error_code ec;
    if (std::filesystem::is_regular_file(exe, ec) && ::access(exe.c_str(), X_OK) == 0) return exe;
    at = end + 1;
  }
  return "";
#endif
}

std::string video_command(const std::string& pattern, const std::string& video) {
  // Quoted where a shell would read a character otherwise (the pad filter's
  // parentheses, a space in a folder's name).
  std::string s = "ffmpeg";
  for (const std::string& a : video_args(pattern, video)) {
    const bool plain =
        a.find_first_not_of(
            "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_./%:=+-") ==
        std::string::npos;
    s += plain ? " " + a : " '" + a + "'";
  }
  return s;
}

std::string encode_video(const std::string& ffmpeg, const std::string& pattern,
                         const std::string& video) {
#if defined(__EMSCRIPTEN__)
  (void)ffmpeg, (void)pattern, (void)video;
  return "no ffmpeg in the browser";
#else
  std::error_code ec;
  if (std::filesystem::exists(std::filesystem::symlink_status(video, ec)))
    return video + " exists (a video never replaces a file)";
  if (ffmpeg.empty()) return "ffmpeg is not installed";
  std::vector<std::string> args = video_args(pattern, video);
  args.insert(args.begin(), ffmpeg);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  int status = 0;
  if (posix_spawn(&pid, ffmpeg.c_str(), nullptr, nullptr, argv.data(), environ) != 0)
    return "could not start " + ffmpeg;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return "ffmpeg could not make " + video + " (exit status " +
           std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")";
  return "";
#endif
}

}  // namespace femxdem::io
