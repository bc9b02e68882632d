// One Vulkan context with validation for a whole test program. Tests that need a GPU derive
// from GpuTest: where no Vulkan device exists they skip, with the reason, unless the
// environment sets VOLTRA_REQUIRE_GPU=1 (scripts/test.sh and CI do): then they fail, so that
// a machine without lavapipe cannot pass the suite. After each test the validation log must
// be empty: any message fails the test that caused it.
#pragma once

#include <memory>

#include <gtest/gtest.h>

#include "gpu/context.hpp"

namespace voltra::test {

// Null where no device could be created (the reason is in gpuUnavailableReason()).
gpu::Context* sharedContext();
const std::string& gpuUnavailableReason();
// VOLTRA_REQUIRE_GPU is set to 1: a missing device is a failure, not a skip.
bool gpuRequired();

class GpuTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  gpu::Context& context() { return *sharedContext(); }
};

}  // namespace voltra::test
