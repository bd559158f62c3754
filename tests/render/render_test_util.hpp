#pragma once
// Shared helpers of the pixel tests.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "femxdem/render/image.hpp"

namespace render_test {

inline std::string ref_path(const std::string& name) {
  return std::string(FEMXDEM_REF_DIR) + "/" + name;
}

// Compares `actual` with tests/data/ref/NAME: per-channel tolerance `tol`,
// at most `max_fraction` of the pixels differing. On failure writes
// NAME.actual.png and NAME.diff.png into the build tree. With
// FEMXDEM_UPDATE_REFS=1 the reference is (re)written instead.
inline bool matches_reference(const femxdem::render::Image& actual, const std::string& name,
                              int tol = 8, double max_fraction = 0.005) {
  using namespace femxdem::render;
  if (const char* u = std::getenv("FEMXDEM_UPDATE_REFS"); u && std::string(u) == "1") {
    REQUIRE(write_png(actual, ref_path(name)));
    WARN("reference rewritten: " << ref_path(name));
    return true;
  }
  Image expected;
  std::string err;
  if (!read_png(ref_path(name), expected, &err)) {
    FAIL_CHECK(err << " (run with FEMXDEM_UPDATE_REFS=1 to create it)");
    return false;
  }
  Image diff;
  const ImageDiff d = compare_images(expected, actual, tol, &diff);
  const bool ok = d.same_size && d.fraction() <= max_fraction;
  if (!ok) {
    std::filesystem::create_directories(FEMXDEM_DIFF_DIR);
    const std::string base = std::string(FEMXDEM_DIFF_DIR) + "/" + name;
    write_png(actual, base + ".actual.png");
    write_png(diff, base + ".diff.png");
    UNSCOPED_INFO("differing pixels " << d.differing << " / " << d.total << " (max channel diff "
                                      << d.max_channel_diff << "); see " << base << ".diff.png");
  }
  return ok;
}

}  // namespace render_test
