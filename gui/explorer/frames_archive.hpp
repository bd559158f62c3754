#pragma once
// Export frames as one .zip, the browser build's download (a page that
// starts a download per frame gets Chromium's "download multiple files"
// prompt): the frames the panels hand over (frame_range.hpp), encoded by
// the desktop's PNG writer, stored (io/zip_store.hpp) under the desktop's
// folder and file names (export_names.hpp), so that unzipping it gives the
// desktop's folder. Frame 1 starts an archive; take() ends it, with every
// frame or, after a Cancel, those handed over before it.
#include <cstdint>
#include <ctime>
#include <optional>
#include <string>
#include <vector>

#include "femxdem/io/zip_store.hpp"
#include "femxdem/render/image.hpp"

namespace femxdem::explorer {

class FramesArchive {
 public:
  // Frame `frame` (from 1) of `frames`, of panel `panel`'s load steps
  // first..last. True when it is in the archive, as `name`
  // (DIR/frame-00001.png); else `error` says why. `mtime`: the files' time.
  bool add(const std::string& panel, const render::Image& image, int frame, int frames, int first,
           int last, std::time_t mtime, std::string& name, std::string& error);
  bool open() const { return open_.has_value(); }
  // The archive's folder (DIR, explorer-frames-PANEL-stepAAAAA-BBBBB), its
  // frames so far and the range's length.
  const std::string& dir() const { return open_->dir; }
  std::size_t files() const { return open_->zip.files(); }
  int total() const { return open_->total; }
  // The archive so far, to be named DIR.zip; the next frame 1 starts another.
  std::vector<std::uint8_t> take();

 private:
  struct Open {
    std::string dir;
    io::ZipStore zip;
    int total = 0;
  };
  std::optional<Open> open_;
};

}  // namespace femxdem::explorer
