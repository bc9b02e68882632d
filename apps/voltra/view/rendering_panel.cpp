// The rendering panel: mode, step, shading and its coefficients, jitter, the camera's
// reset and axis views, screenshot and save.
#include <imgui.h>

#include "scene/scene_enums.hpp"
#include "view/panel.hpp"

namespace voltra::view {
namespace {

bool inputPath(const char* label, std::string& path) {
  char buffer[512];
  std::snprintf(buffer, sizeof(buffer), "%s", path.c_str());
  if (!ImGui::InputText(label, buffer, sizeof(buffer))) return false;
  path = buffer;
  return true;
}

class RenderingPanel final : public Panel {
 public:
  void draw(PanelContext& c) override {
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(250, 0), ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Rendering")) {
      ImGui::End();
      return;
    }
    Scene& s = c.settings;
    int mode = static_cast<int>(s.mode);
    if (ImGui::BeginCombo("mode", std::string(nameOf(s.mode)).c_str())) {
      for (const auto& entry : EnumNames<BlendMode>::kTable) {
        if (ImGui::Selectable(std::string(entry.name).c_str(), entry.value == s.mode)) {
          mode = static_cast<int>(entry.value);
        }
      }
      ImGui::EndCombo();
    }
    if (mode != static_cast<int>(s.mode)) {
      s.mode = static_cast<BlendMode>(mode);
      c.edited = true;
    }
    float step = static_cast<float>(s.step);
    if (ImGui::SliderFloat("step (voxels)", &step, 0.0625f, 4.0f, "%.4f", ImGuiSliderFlags_Logarithmic)) {
      s.step = step;
      c.edited = true;
    }
    c.edited |= ImGui::Checkbox("shading", &s.shading.enabled);
    if (s.shading.enabled) {
      float k[4] = {float(s.shading.ka), float(s.shading.kd), float(s.shading.ks), float(s.shading.shininess)};
      if (ImGui::SliderFloat3("ka kd ks", k, 0.0f, 1.0f) | ImGui::SliderFloat("shininess", &k[3], 1.0f, 128.0f)) {
        s.shading.ka = k[0];
        s.shading.kd = k[1];
        s.shading.ks = k[2];
        s.shading.shininess = k[3];
        c.edited = true;
      }
    }
    c.edited |= ImGui::Checkbox("jitter", &s.jitter);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("jittered rays; still frames average seeds");
    ImGui::TextDisabled("mode, shading, jitter: rebuilt on release");
    ImGui::Separator();
    if (ImGui::Button("reset camera")) c.requests.resetCamera = true;
    static const char* kViews[] = {"+x", "-x", "+y", "-y", "+z", "-z"};
    for (int i = 0; i < 6; ++i) {
      if (i > 0) ImGui::SameLine();
      if (ImGui::Button(kViews[i])) c.requests.view = static_cast<AxisView>(i);
    }
    ImGui::Separator();
    inputPath("##shot", c.screenshotPath);
    ImGui::SameLine();
    if (ImGui::Button("screenshot")) c.requests.screenshot = true;
    inputPath("##scene", c.scenePath);
    ImGui::SameLine();
    if (ImGui::Button("save scene")) c.requests.saveScene = true;
    ImGui::End();
  }
};

}  // namespace

std::unique_ptr<Panel> makeRenderingPanel() { return std::make_unique<RenderingPanel>(); }

}  // namespace voltra::view
