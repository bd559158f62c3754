// femxdem_image_compare EXPECTED ACTUAL [TOL] [MAX_FRACTION] [DIFF.png]: the
// pixel comparison of the reference tests, for shell tests (GUI vs headless).
// Exit 0 if the sizes match and at most MAX_FRACTION of the pixels differ by
// more than TOL in a channel; 1 otherwise (writing DIFF.png if given).
#include <cstdio>
#include <cstdlib>
#include <string>

#include "femxdem/render/image.hpp"

int main(int argc, char** argv) {
  using namespace femxdem::render;
  if (argc < 3) {
    std::fprintf(stderr, "usage: femxdem_image_compare EXPECTED ACTUAL [TOL=8] [MAX_FRACTION=0.005] [DIFF.png]\n");
    return 2;
  }
  const int tol = argc > 3 ? std::atoi(argv[3]) : 8;
  const double max_fraction = argc > 4 ? std::atof(argv[4]) : 0.005;
  Image a, b;
  std::string err;
  if (!read_png(argv[1], a, &err) || !read_png(argv[2], b, &err)) {
    std::fprintf(stderr, "femxdem_image_compare: %s\n", err.c_str());
    return 2;
  }
  Image diff;
  const ImageDiff d = compare_images(a, b, tol, &diff);
  std::printf("%dx%d vs %dx%d: %ld of %ld pixels differ by more than %d (%.4f %%), max channel diff %d\n",
              a.width, a.height, b.width, b.height, d.differing, d.total, tol, 100 * d.fraction(),
              d.max_channel_diff);
  const bool ok = d.same_size && d.fraction() <= max_fraction;
  if (!ok && argc > 5) write_png(diff, argv[5]);
  return ok ? 0 : 1;
}
