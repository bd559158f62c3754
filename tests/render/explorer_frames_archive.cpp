// Export frames as one .zip (gui/explorer/frames_archive.hpp), the browser
// build's download, without a browser: the archive is the ZIP of the
// desktop's folder and file names holding the desktop's PNG bytes of each
// frame; taken after a Cancel it holds the frames handed over before it,
// and the next frame 1 starts a new archive.
#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "femxdem/io/zip_store.hpp"
#include "femxdem/render/image.hpp"
#include "frames_archive.hpp"

using namespace femxdem;
using explorer::FramesArchive;

namespace {

render::Image picture(int k) {  // a different small picture for each frame
  return render::Image(32 + k, 24, frame::Rgba{static_cast<std::uint8_t>(40 * k), 90, 200, 255});
}

}  // namespace

TEST_CASE("explorer: Export frames' archive is the desktop's folder of PNGs, stored",
          "[explorer]") {
  const std::time_t t = 1798200000;  // any fixed time: the files' dates
  FramesArchive archive;
  CHECK_FALSE(archive.open());
  io::ZipStore want(t);
  std::string name, error;
  for (int k = 1; k <= 3; ++k) {
    REQUIRE(archive.add("macro", picture(k), k, 3, 2, 4, t, name, error));
    CHECK(name == "explorer-frames-macro-step00002-00004/frame-0000" + std::to_string(k) + ".png");
    REQUIRE(want.add(name, render::encode_png(picture(k))));
  }
  CHECK(archive.dir() == "explorer-frames-macro-step00002-00004");
  CHECK(archive.files() == 3);
  CHECK(archive.total() == 3);
  CHECK(archive.take() == want.bytes());
  CHECK_FALSE(archive.open());

  // Cancelled after 2 of 5: those two; a new export starts a new archive.
  io::ZipStore part(t);
  for (int k = 1; k <= 2; ++k) {
    REQUIRE(archive.add("ve", picture(k), k, 5, 0, 4, t, name, error));
    REQUIRE(part.add(name, render::encode_png(picture(k))));
  }
  CHECK(archive.files() == 2);
  CHECK(archive.total() == 5);
  CHECK(archive.take() == part.bytes());
  REQUIRE(archive.add("plot1", picture(1), 1, 1, 7, 7, t, name, error));
  CHECK(name == "explorer-frames-plot1-step00007-00007/frame-00001.png");
  CHECK(archive.files() == 1);
  // A frame that cannot be encoded is not added, and says why.
  CHECK_FALSE(archive.add("plot1", render::Image(), 2, 2, 7, 8, t, name, error));
  CHECK(error == "empty image");
  CHECK(archive.files() == 1);
}

TEST_CASE("render: encode_png gives the bytes write_png writes", "[explorer]") {
  const render::Image img = picture(3);
  const std::vector<std::uint8_t> png = render::encode_png(img);
  REQUIRE(png.size() > 8);
  CHECK(std::string(png.begin() + 1, png.begin() + 4) == "PNG");
  const std::string path = "femxdem_encode_png_test.png";
  REQUIRE(render::write_png(img, path));
  std::ifstream in(path, std::ios::binary);
  const std::vector<std::uint8_t> file((std::istreambuf_iterator<char>(in)),
                                       std::istreambuf_iterator<char>());
  in.close();
  render::Image back;
  REQUIRE(render::read_png(path, back));
  std::remove(path.c_str());
  CHECK(file == png);
  CHECK(back.width == img.width);
  CHECK(back.height == img.height);
  CHECK(back.rgba == img.rgba);
}
