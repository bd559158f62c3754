#pragma once
// RGBA8 images, PNG input/output and the comparison used by the pixel tests.
// No GL here.
#include <cstdint>
#include <string>
#include <vector>

#include "femxdem/frame/types.hpp"

namespace femxdem::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width·height·4, top row first
  Image() = default;
  Image(int w, int h, frame::Rgba fill = frame::colors::background);
  frame::Rgba at(int x, int y) const;
  void set(int x, int y, frame::Rgba c);
  // Copies `src` with its top-left corner at (x, y), clipped.
  void blit(const Image& src, int x, int y);
};

// The PNG's bytes (empty, and why in *error, when it cannot be encoded):
// what write_png writes, for a shell that hands them on (the browser's
// downloads) instead of writing a file.
std::vector<std::uint8_t> encode_png(const Image& img, std::string* error = nullptr);
// Returns false (and says why in *error) on I/O failure.
bool write_png(const Image& img, const std::string& path, std::string* error = nullptr);
bool read_png(const std::string& path, Image& img, std::string* error = nullptr);

struct ImageDiff {
  bool same_size = false;
  long differing = 0;  // pixels with any channel differing by more than the tolerance
  long total = 0;
  int max_channel_diff = 0;
  double fraction() const { return total > 0 ? static_cast<double>(differing) / total : 1.0; }
};
// Per-channel tolerance; `diff` (if given) becomes an image of the
// differences: red where pixels differ, faded grey copy of `expected` elsewhere.
ImageDiff compare_images(const Image& expected, const Image& actual, int tolerance,
                         Image* diff = nullptr);

}  // namespace femxdem::render
