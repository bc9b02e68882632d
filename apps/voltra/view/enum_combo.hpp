// A Dear ImGui combo over an enum's name table (scene/scene_enums.hpp), for the panels.
#pragma once

#include <string>

#include <imgui.h>

#include "scene/scene_enums.hpp"

namespace voltra::view {

// True where the choice changed.
template <typename Enum>
bool enumCombo(const char* label, Enum& value) {
  bool changed = false;
  if (ImGui::BeginCombo(label, std::string(nameOf(value)).c_str())) {
    for (const auto& entry : EnumNames<Enum>::kTable) {
      if (ImGui::Selectable(std::string(entry.name).c_str(), entry.value == value) && entry.value != value) {
        value = entry.value;
        changed = true;
      }
    }
    ImGui::EndCombo();
  }
  return changed;
}

}  // namespace voltra::view
