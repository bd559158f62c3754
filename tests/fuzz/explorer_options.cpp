// The explorer's option cases (fuzz.hpp): femxdem-explorer --open RUN with
// one option given a value it must refuse. Every value here is invalid by the
// documented ranges (docs/explorer.md), so the only right answer is exit 2
// and a message naming the option, before any window (the fuzzer runs with
// no display: a value wrongly taken would end in "no display" instead).
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "fuzz.hpp"

namespace femxdem::fuzz {

void explorer_option_case(Case& c, Rng& rng, const std::string& explorer,
                          const std::filesystem::path& run, const std::filesystem::path& work) {
  // Option, value, and what the message must name.
  static const std::vector<std::array<const char*, 3>> bad = {
      {"--size", "abc", "--size"},
      {"--size", "100000x100000", "--size"},
      {"--size", "319x240", "--size"},
      {"--size", "640x239", "--size"},
      {"--size", "8193x600", "--size"},
      {"--size", "x", "--size"},
      {"--size", "640x", "--size"},
      {"--size", "-640x-480", "--size"},
      {"--size", "640x480x2", "--size"},
      {"--size", "99999999999999999999x480", "--size"},
      {"--select", "1073741825:2", "--select"},
      {"--select", "536870913:1", "--select"},
      {"--select", "0:1", "--select"},
      {"--select", "1:0", "--select"},
      {"--select", "1:5", "--select"},
      {"--select", "-1:1", "--select"},
      {"--select", "abc", "--select"},
      {"--select", "3", "--select"},
      {"--select", ":", "--select"},
      {"--select", "1:2:3", "--select"},
      {"--select", "99999999999999999999:1", "--select"},
      {"--select", "9:1", "--select"},  // femxdem-tiny has 8 elements
      {"--quit-after", "abc", "--quit-after"},
      {"--quit-after", "-1", "--quit-after"},
      {"--quit-after", "nan", "--quit-after"},
      {"--quit-after", "inf", "--quit-after"},
      {"--quit-after", "5s", "--quit-after"},
      {"--screenshot-after-steps", "-1", "--screenshot-after-steps"},
      {"--screenshot-after-steps", "1000001", "--screenshot-after-steps"},
      {"--screenshot-after-steps", "1.5", "--screenshot-after-steps"},
      {"--screenshot", "", "--screenshot"},  // the work folder, below
      {"--screenshot", "/nonexistent-femxdem-dir/shot.png", "--screenshot"},
      {"--macro-screenshot", "", "--macro-screenshot"},
      {"--event-log", "", "--event-log"},
      {"--ui-scale", "abc", "--ui-scale"},
      {"--ui-scale", "0.49", "--ui-scale"},
      {"--ui-scale", "4.01", "--ui-scale"},
      {"--ui-scale", "nan", "--ui-scale"},
      {"--ui-scale", "inf", "--ui-scale"},
      {"--ui-scale", "-1", "--ui-scale"},
      {"--ui-scale", "2x", "--ui-scale"},
      {"--bogus", "1", "unknown option"},
  };
  const auto& [option, value, names] = bad[pick(rng, bad.size())];
  // An empty value stands for a folder given as an output file.
  const std::string v = *value ? std::string(value) : work.string();
  c.program = explorer;
  c.family = "explorer options";
  c.mutation = std::string(option) + " " + v;
  c.args = {"--open", run.string(), option, v};
  c.expects = "";
  c.must_exit = 2;
  c.message = std::string("femxdem-explorer: .*") + names;
}

}  // namespace femxdem::fuzz
