#include "timeline.hpp"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cstdio>

#include "flow_row.hpp"
#include "key_presses.hpp"

namespace femxdem::explorer {

void Timeline::go_to(int k, int last) {
  if (k >= last) {
    follow_ = true;
    return;
  }
  follow_ = false;
  index_ = std::max(0, k);
}

void Timeline::controls(const frame::RunSnapshot& live, EventLog& log) {
  // The keys pressed since the last frame, taken even when there is nothing
  // to show yet, so that no press acts frames later.
  KeyPresses& keys = key_presses();
  const auto presses = [&keys](ImGuiKey key) { return keys.take(ImGui::GetKeyIndex(key)); };
  const int left = presses(ImGuiKey_LeftArrow), right = presses(ImGuiKey_RightArrow);
  const int home = presses(ImGuiKey_Home), end = presses(ImGuiKey_End);
  const int last = static_cast<int>(live.history.size()) - 1;
  if (last < 0) return;
  int k = follow_ ? last : std::min(index_, last);
  ImGui::TextUnformatted("Timeline");
  ImGui::SetNextItemWidth(-1);
  // The slider's text: the step shown and its strain (the live step is marked).
  char label[64];
  const frame::StepRecord& r = *live.history[static_cast<std::size_t>(k)];
  // The slider takes it as its format: a per cent sign doubled, as printf wants it.
  std::snprintf(label, sizeof label, "step %d  e11 %.3f %%%%%s", r.step, r.eps11,
                k == last ? "  (live)" : "");
  if (ImGui::SliderInt("##timeline", &k, 0, last, label, ImGuiSliderFlags_AlwaysClamp))
    go_to(k, last);
  // The band onset of the localisation indicator (acoustic_det <= 0 at a
  // point): a red tick on the slider at that step, and a button to go there.
  const int onset = frame::band_onset_index(live);
  if (onset >= 0 && last > 0) {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    const float x = a.x + (b.x - a.x) * static_cast<float>(onset) / static_cast<float>(last);
    ImGui::GetWindowDrawList()->AddLine(ImVec2(x, a.y), ImVec2(x, b.y), IM_COL32(220, 40, 40, 255),
                                        3.0f);
  }
  if (onset != onset_logged_) {
    if (onset >= 0)
      log.write("timeline band onset at step %d",
                live.history[static_cast<std::size_t>(onset)]->step);
    onset_logged_ = onset;
  }
  {  // where it is (when it moves), for the end-to-end tests' drags
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    const std::array<int, 3> at{static_cast<int>(a.x), static_cast<int>(b.x),
                                static_cast<int>(0.5f * (a.y + b.y))};
    if (at != slider_logged_) log.write("timeline slider at %d %d %d", at[0], at[1], at[2]);
    slider_logged_ = at;
  }
  // One row of buttons, wrapped where the panel is narrow (flow_row.hpp).
  const auto button = [](const char* text) {
    flow::same_line_if_fits(flow::button_width(text));
    return ImGui::Button(text);
  };
  if (ImGui::Button("|<")) go_to(0, last);
  if (button("<")) go_to(k - 1, last);
  if (button(">")) go_to(k + 1, last);
  if (button(">| live")) go_to(last, last);
  if (onset >= 0) {
    char onset_label[64];
    std::snprintf(onset_label, sizeof onset_label, "band onset: step %d",
                  live.history[static_cast<std::size_t>(onset)]->step);
    if (button(onset_label)) go_to(onset, last);
    {  // where it is (when it moves), for the GUI tests' clicks
      const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
      const std::array<int, 2> at{static_cast<int>(0.5f * (a.x + b.x)),
                                  static_cast<int>(0.5f * (a.y + b.y))};
      if (at != onset_button_logged_) log.write("band onset button at %d %d", at[0], at[1]);
      onset_button_logged_ = at;
    }
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "first step where acoustic_det <= 0 at a Gauss point (red tick):\n"
          "the homogenised tangent loses ellipticity there");
  }
  // Keys, one step per press (key_presses.hpp: ImGui's own repeat, on frame
  // time, made one press two steps when frames were slow); not while the
  // user types a number (the Run-to field).
  if (!ImGui::GetIO().WantTextInput) {
    if (left + right > 0) go_to(k - left + right, last);
    if (home > 0) go_to(0, last);
    if (end > 0) go_to(last, last);
  }
  if (!follow_)
    ImGui::TextWrapped("showing a past step; the run is at step %lld (End: follow it)",
                       static_cast<long long>(live.step));
  const int now = index();
  if (now != logged_) {
    const int shown_k = now < 0 ? last : now;
    log.write("timeline step %d eps11 %.4f%s",
              live.history[static_cast<std::size_t>(shown_k)]->step,
              live.history[static_cast<std::size_t>(shown_k)]->eps11, now < 0 ? " live" : "");
    logged_ = now;
  }
}

const frame::RunSnapshot& Timeline::shown(const frame::RunSnapshot& live) {
  if (follow_ || index_ + 1 >= static_cast<int>(live.history.size())) return live;
  if (cached_version_ != live.version || cached_index_ != index_) {
    cached_ = frame::snapshot_at_step(live, index_);
    cached_version_ = live.version;
    cached_index_ = index_;
  }
  return cached_;
}

}  // namespace femxdem::explorer
