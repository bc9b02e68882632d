#include "view/ui_context.hpp"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_vulkan.h>

#include "core/error.hpp"

namespace voltra::view {

UiContext::UiContext(Window& window) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  ImGui::StyleColorsDark();
  if (!ImGui_ImplGlfw_InitForVulkan(window.handle(), true)) {
    ImGui::DestroyContext();
    fail("Dear ImGui's GLFW backend did not initialise");
  }
}

UiContext::~UiContext() {
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

void UiContext::newFrame() {
  ImGui_ImplVulkan_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

bool UiContext::wantsMouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool UiContext::wantsKeyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }

}  // namespace voltra::view
