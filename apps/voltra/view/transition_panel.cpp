// The transitions panel (scenes with `animation`): t as a slider and as k of t = k / 2^24,
// stepped by 1, 2^8 and 2^16 (buttons and the mouse wheel over the slider), jumps to the
// previous and next level border (buttons, [ and ]), and play/pause at a speed. Each change edits the settings' k,
// which reaches the renderers through their change path (Renderer::setAnimationStep): nothing is rebuilt.
#include <imgui.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "view/panel.hpp"
#include "view/transition_steps.hpp"

namespace voltra::view {
namespace {

class TransitionPanel final : public Panel {
 public:
  void draw(PanelContext& c) override {
    if (!c.settings.animation) return;
    AnimationSettings& animation = *c.settings.animation;
    const uint32_t before = animation.k;
    if (ImGui::Begin("transition")) {
      float t = float(animation.t());
      if (ImGui::SliderFloat("t", &t, 0.0f, 1.0f, "%.6f"))
        animation.k = uint32_t(std::lround(double(t) * double(kTransitionSteps)));
      if (ImGui::IsItemHovered() && ImGui::GetIO().MouseWheel != 0.0f) {
        const int64_t step = ImGui::GetIO().KeyShift ? 1 << 16 : (ImGui::GetIO().KeyCtrl ? 1 : 1 << 8);
        animation.k = steppedK(animation.k, int64_t(ImGui::GetIO().MouseWheel) * step);
      }
      ImGui::Text("k = %u of 2^24", animation.k);
      for (const int64_t step : {int64_t(1) << 16, int64_t(1) << 8, int64_t(1)}) {
        ImGui::PushID(int(step));
        if (ImGui::Button("-")) animation.k = steppedK(animation.k, -step);
        ImGui::SameLine();
        if (ImGui::Button("+")) animation.k = steppedK(animation.k, step);
        ImGui::SameLine();
        ImGui::Text("%lld", static_cast<long long>(step));
        ImGui::PopID();
      }
      borders(c, animation);
      if (ImGui::Button(playing_ ? "pause" : "play")) playing_ = !playing_;
      ImGui::SameLine();
      ImGui::SliderFloat("speed (t/s)", &speed_, -0.5f, 0.5f, "%.3f");
      if (playing_) {
        animation.k = playedK(animation.k, speed_, c.status.loopMs);
        if ((speed_ > 0.0f && animation.k == kTransitionSteps) || (speed_ < 0.0f && animation.k == 0)) playing_ = false;
      }
    }
    ImGui::End();
    c.edited = c.edited || animation.k != before;
  }

 private:
  // Jumps to the previous or next k at which a level departs or arrives (nextBorderK); the
  // keys act while no text field has the keyboard. Dear ImGui 1.86's GLFW backend indexes
  // KeysDown by GLFW key code.
  static void borders(PanelContext& c, AnimationSettings& animation) {
    if (!c.transition) {
      ImGui::TextDisabled("level borders: once the renderer is built");
      return;
    }
    const bool keys = !ImGui::GetIO().WantTextInput;
    int direction = 0;
    if (ImGui::Button("< border") || (keys && ImGui::IsKeyPressed(GLFW_KEY_LEFT_BRACKET))) direction = -1;
    ImGui::SameLine();
    if (ImGui::Button("border >") || (keys && ImGui::IsKeyPressed(GLFW_KEY_RIGHT_BRACKET))) direction = 1;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("the next k at which a level departs or arrives ([ and ])");
    if (direction != 0) {
      if (const std::optional<uint32_t> k = nextBorderK(*c.transition, animation.k, direction)) animation.k = *k;
    }
    const anim::MovedLevels moved = anim::movedLevelsAt(*c.transition, animation.k);
    ImGui::SameLine();
    ImGui::Text("%u departed, %u arrived of %d", moved.departed, moved.arrived, c.transition->levels);
  }

  bool playing_ = false;
  float speed_ = 0.1f;
};

}  // namespace

std::unique_ptr<Panel> makeTransitionPanel() { return std::make_unique<TransitionPanel>(); }

}  // namespace voltra::view
