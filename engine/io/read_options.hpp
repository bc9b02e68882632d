// What the scene may tell a reader beyond the path, and the component choice every
// multi-component reader makes the same way.
#pragma once

#include <filesystem>
#include <optional>

namespace voltra::io {

struct ReadOptions {
  std::optional<int> component;  // volume.component: which sample of a multi-component voxel
};

// 0 for single-component data; the requested component otherwise, or an error naming the
// file that says how many there are and how to choose.
// `noun` names what is counted ("components per voxel", "frames").
int pickComponent(const std::filesystem::path& file, int components, const ReadOptions& options,
                  const char* noun = "components per voxel");

}  // namespace voltra::io
