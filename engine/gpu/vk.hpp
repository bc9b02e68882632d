// The one include for Vulkan-Hpp in voltra: configuration macros live here so every
// translation unit (and the precompiled header) sees the same settings.
#pragma once

#define VULKAN_HPP_NO_STRUCT_CONSTRUCTORS  // designated initializers name each field
#define VULKAN_HPP_NO_SPACESHIP_OPERATOR
#include <vulkan/vulkan_raii.hpp>
