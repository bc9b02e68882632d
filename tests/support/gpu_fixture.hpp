// One Vulkan context with validation for a whole test program. Tests that need a GPU use
// VOLTRA_REQUIRE_GPU(); it skips (never fails) where no Vulkan device exists. After each
// test the validation log must be empty: any message fails the test that caused it.
#pragma once

#include <memory>

#include <gtest/gtest.h>

#include "gpu/context.hpp"

namespace voltra::test {

// Null where no device could be created (the reason is in gpuUnavailableReason()).
gpu::Context* sharedContext();
const std::string& gpuUnavailableReason();

class GpuTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  gpu::Context& context() { return *sharedContext(); }
};

}  // namespace voltra::test
