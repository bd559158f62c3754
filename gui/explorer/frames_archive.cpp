#include "frames_archive.hpp"

#include <utility>

#include "export_names.hpp"

namespace femxdem::explorer {

bool FramesArchive::add(const std::string& panel, const render::Image& image, int frame, int frames,
                        int first, int last, std::time_t mtime, std::string& name,
                        std::string& error) {
  if (frame == 1 || !open_) {
    // Named in an empty folder: the desktop's first name (the browser keeps
    // repeated downloads apart itself).
    const std::string dir = unused_frames_dir("/nonexistent-femxdem", panel, first, last);
    open_ = Open{dir.substr(dir.rfind('/') + 1), io::ZipStore(mtime), frames};
  }
  name = open_->dir + "/" + frame_file_name(frame);
  const std::vector<std::uint8_t> png = render::encode_png(image, &error);
  if (png.empty()) return false;
  if (!open_->zip.add(name, png)) {
    error = "the .zip would pass ZIP's 4 GiB or 65535 files";
    return false;
  }
  return true;
}

std::vector<std::uint8_t> FramesArchive::take() {
  std::vector<std::uint8_t> bytes = open_ ? open_->zip.bytes() : std::vector<std::uint8_t>{};
  open_.reset();
  return bytes;
}

}  // namespace femxdem::explorer
