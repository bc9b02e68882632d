// The status line: which refinement stage the frame on screen comes from, its size, frame
// and pass times, samples, splats and line segments drawn, the last renderer built and the
// last message; the error estimate of the full-quality frame on demand (a button).
#include <imgui.h>

#include "view/panel.hpp"

namespace voltra::view {
namespace {

class StatusPanel final : public Panel {
 public:
  void draw(PanelContext& c) override {
    const ImGuiViewport* viewport = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(viewport->Pos.x, viewport->Pos.y + viewport->Size.y), ImGuiCond_Always,
                            ImVec2(0.0f, 1.0f));
    ImGui::SetNextWindowSize(ImVec2(viewport->Size.x, 0.0f), ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(0.6f);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing;
    if (ImGui::Begin("status", nullptr, flags)) {
      const ViewStatus& s = c.status;
      std::string passes;
      for (const render::PassTime& pass : s.passes) {
        char item[64];
        std::snprintf(item, sizeof(item), "%s %.1f ", pass.name.c_str(), pass.ms);
        passes += item;
      }
      ImGui::TextWrapped("%s %dx%d of %dx%d%s | render %.1f ms, frame %.1f ms (%.1f/s) | %s| %.2f M samples",
                         std::string(stageName(s.stage)).c_str(), s.size.x, s.size.y, s.fullSize.x, s.fullSize.y,
                         s.accumulated > 1 ? (" x" + std::to_string(s.accumulated)).c_str() : "", s.renderMs, s.loopMs,
                         s.loopMs > 0.0 ? 1000.0 / s.loopMs : 0.0, passes.c_str(), double(s.samples) * 1e-6);
      if (s.splats > 0 || s.lines > 0) ImGui::Text("%zu splats, %zu line segments drawn", s.splats, s.lines);
      // On demand only: the estimate renders the full frame several times more (seconds on lavapipe).
      if (ImGui::SmallButton("error estimate")) c.requests.errorEstimate = true;
      ImGui::SameLine();
      ImGui::TextWrapped("%s", s.estimate.empty() ? "of the full-quality frame, on demand" : s.estimate.c_str());
      if (!s.message.empty()) ImGui::TextWrapped("%s", s.message.c_str());
    }
    ImGui::End();
  }
};

}  // namespace

std::unique_ptr<Panel> makeStatusPanel() { return std::make_unique<StatusPanel>(); }

}  // namespace voltra::view
