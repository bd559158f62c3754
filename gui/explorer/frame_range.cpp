#include "frame_range.hpp"

#include <imgui.h>

#include "flow_row.hpp"

namespace femxdem::explorer {

namespace {

std::string centre_of_last_item() {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  return std::to_string(static_cast<int>(0.5f * (a.x + b.x))) + " " +
         std::to_string(static_cast<int>(0.5f * (a.y + b.y)));
}

}  // namespace

bool FrameRangeControls::draw(int last, bool can_video, const NoVideo& no_video, bool download,
                              EventLog& log, std::string& error) {
  const float em = ImGui::GetFontSize() / 13.0f;
  if (active_) {
    ImGui::TextWrapped("frames: %d/%d (step %d)", done_, total(), step());
    ImGui::ProgressBar(static_cast<float>(done_) / static_cast<float>(total()),
                       ImVec2(flow::fitted_item_width(120 * em, ""), 0));
    flow::same_line_if_fits(flow::button_width("Cancel##frames"));
    const bool cancel = ImGui::Button("Cancel##frames");
    const std::string at = "frames cancel button at " + centre_of_last_item();
    if (at != logged_) log.write("%s", at.c_str());
    logged_ = at;
    if (cancel) {
      active_ = false;
      log.write("frames cancelled after %d of %d", done_, total());
    }
    return false;
  }
  // Each widget beside the previous one where it fits (flow_row.hpp).
  ImGui::TextUnformatted("Frames: steps");
  flow::same_line_if_fits(40 * em);
  ImGui::SetNextItemWidth(40 * em);
  ImGui::InputInt("##frames_a", &a_, 0, 0);
  const std::string a_at = centre_of_last_item();
  // "to B" wraps as one: a "to" at a line's end would read as the next line's.
  flow::same_line_if_fits(flow::text_width("to") + ImGui::GetStyle().ItemSpacing.x + 40 * em);
  ImGui::TextUnformatted("to");
  flow::same_line_if_fits(40 * em);
  ImGui::SetNextItemWidth(40 * em);
  ImGui::InputInt("##frames_b", &b_, 0, 0);
  const std::string b_at = centre_of_last_item();
  // On its own line: beside the fields it would leave a 250-em panel.
  const bool pressed = ImGui::Button("Export frames");
  const std::string button_at = centre_of_last_item();
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(download ? "load steps A to B of the panel chosen above, at W x H, as "
                                 "frame-00001.png ... in one .zip download"
                               : "load steps A to B of the panel chosen above, at W x H, as "
                                 "frame-00001.png ...");
  const std::string at = "frames from at " + a_at + " to at " + b_at + " button at " + button_at +
                         " steps " + std::to_string(a_) + " " + std::to_string(b_);
  if (at != logged_) log.write("%s", at.c_str());
  logged_ = at;
  // The video: a tick box where ffmpeg can make it, else why there is none.
  std::string video_at;
  if (can_video) {
    flow::same_line_if_fits(flow::check_width("video (frames.mp4)"));
    ImGui::Checkbox(flow::fitted_check_label("video (frames.mp4)").c_str(), &video_);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "the frames as frames.mp4 in their folder too (ffmpeg, H.264, 10 frames/s)");
    video_at =
        "frames video " + std::string(video_ ? "on" : "off") + " at " + centre_of_last_item();
  } else {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    ImGui::TextWrapped("no video: %s (%s)", no_video.why.c_str(), no_video.hint.c_str());
    ImGui::PopStyleColor();
    video_at = "frames video unavailable: " + no_video.why;
  }
  if (video_at != video_logged_) log.write("%s", video_at.c_str());
  video_logged_ = video_at;
  if (!pressed) return false;
  if (a_ < 0 || b_ < a_ || b_ > last) {
    error = "Export frames: steps " + std::to_string(a_) + " to " + std::to_string(b_) +
            ": want 0 <= A <= B <= " + std::to_string(last) + " (the timeline's steps)";
    log.write("frames refused: %s", error.c_str());
    return false;
  }
  active_ = true;
  done_ = 0;
  video_on_ = can_video && video_;
  log.write("frames start steps %d to %d%s", a_, b_, video_on_ ? " video" : "");
  return true;
}

bool FrameRangeControls::advance() {
  if (++done_ >= total()) active_ = false;
  return active_;
}

}  // namespace femxdem::explorer
