#pragma once
// A video of numbered frames through ffmpeg, when it is installed (Debian's
// `ffmpeg`, scripts/setup.sh): `femxdem render DIR --steps A:B --video FILE`
// and the explorer's Export frames share it. ffmpeg runs as a child process
// without a shell (the paths are passed as they are) and never over a file
// (-n); the browser build has no processes and no ffmpeg.
#include <string>

namespace femxdem::io {

constexpr int kVideoFps = 10;  // frames per second of the videos

// ffmpeg's path: the first executable `ffmpeg` in $PATH ("" when none).
std::string find_ffmpeg();

// The frames `pattern` (printf style, "…/frame-%05d.png", numbered from 1)
// as an H.264 MP4 at `video` (yuv420p, the sizes padded to even, as yuv420p
// wants), kVideoFps frames a second, with the ffmpeg at `ffmpeg`. "" when
// written, else why not (a file at `video` is never replaced: "exists").
std::string encode_video(const std::string& ffmpeg, const std::string& pattern,
                         const std::string& video);

// The command encode_video runs, for a message that says how to make the
// video by hand.
std::string video_command(const std::string& pattern, const std::string& video);

}  // namespace femxdem::io
