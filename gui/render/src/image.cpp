#include "femxdem/render/image.hpp"

#include <algorithm>
#include <cstdlib>
#include <exception>

#include "femxdem/io/atomic_file.hpp"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

namespace femxdem::render {

Image::Image(int w, int h, frame::Rgba fill) : width(w), height(h) {
  rgba.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  for (std::size_t k = 0; k < rgba.size(); k += 4) {
    rgba[k] = fill.r;
    rgba[k + 1] = fill.g;
    rgba[k + 2] = fill.b;
    rgba[k + 3] = fill.a;
  }
}

frame::Rgba Image::at(int x, int y) const {
  const std::size_t k = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                         static_cast<std::size_t>(x)) *
                        4;
  return {rgba[k], rgba[k + 1], rgba[k + 2], rgba[k + 3]};
}

void Image::set(int x, int y, frame::Rgba c) {
  const std::size_t k = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                         static_cast<std::size_t>(x)) *
                        4;
  rgba[k] = c.r;
  rgba[k + 1] = c.g;
  rgba[k + 2] = c.b;
  rgba[k + 3] = c.a;
}

void Image::blit(const Image& src, int x0, int y0) {
  for (int y = 0; y < src.height; ++y) {
    const int ty = y0 + y;
    if (ty < 0 || ty >= height) continue;
    for (int x = 0; x < src.width; ++x) {
      const int tx = x0 + x;
      if (tx >= 0 && tx < width) set(tx, ty, src.at(x, y));
    }
  }
}

std::vector<std::uint8_t> encode_png(const Image& img, std::string* error) {
  std::vector<std::uint8_t> out;
  if (img.width <= 0 || img.height <= 0) {
    if (error) *error = "empty image";
    return out;
  }
  const auto put = [](void* to, void* data, int size) {
    const auto* p = static_cast<const std::uint8_t*>(data);
    static_cast<std::vector<std::uint8_t>*>(to)->insert(
        static_cast<std::vector<std::uint8_t>*>(to)->end(), p, p + size);
  };
  if (!stbi_write_png_to_func(put, &out, img.width, img.height, 4, img.rgba.data(),
                              img.width * 4)) {
    if (error) *error = "cannot encode the image";
    out.clear();
  }
  return out;
}

bool write_png(const Image& img, const std::string& path, std::string* error) {
  const std::vector<std::uint8_t> png = encode_png(img, error);
  if (png.empty()) return false;
  // Through AtomicFile: a frame appears whole or not at all, and a FIFO,
  // device or symlink in its place is refused rather than replaced.
  try {
    AtomicFile file(path);
    file.stream().write(reinterpret_cast<const char*>(png.data()),
                        static_cast<std::streamsize>(png.size()));
    file.commit();
  } catch (const std::exception& e) {
    if (error) *error = e.what();
    return false;
  }
  return true;
}

bool read_png(const std::string& path, Image& img, std::string* error) {
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 4);
  if (!data) {
    if (error) *error = "cannot read " + path + ": " + stbi_failure_reason();
    return false;
  }
  img.width = w;
  img.height = h;
  img.rgba.assign(data, data + static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  stbi_image_free(data);
  return true;
}

ImageDiff compare_images(const Image& expected, const Image& actual, int tolerance, Image* diff) {
  ImageDiff d;
  d.same_size = expected.width == actual.width && expected.height == actual.height;
  d.total = static_cast<long>(expected.width) * expected.height;
  if (!d.same_size) {
    d.differing = d.total;
    if (diff) *diff = actual;
    return d;
  }
  if (diff) *diff = Image(expected.width, expected.height);
  for (int y = 0; y < expected.height; ++y)
    for (int x = 0; x < expected.width; ++x) {
      const frame::Rgba a = expected.at(x, y), b = actual.at(x, y);
      const int m = std::max(
          {std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b), std::abs(a.a - b.a)});
      d.max_channel_diff = std::max(d.max_channel_diff, m);
      const bool differs = m > tolerance;
      d.differing += differs;
      if (diff) {
        const auto grey =
            static_cast<std::uint8_t>(255 - (255 - (a.r * 30 + a.g * 59 + a.b * 11) / 100) / 4);
        diff->set(x, y, differs ? frame::Rgba{255, 0, 0, 255} : frame::Rgba{grey, grey, grey, 255});
      }
    }
  return d;
}

}  // namespace femxdem::render
