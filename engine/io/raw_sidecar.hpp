// The raw sidecar: `volume.raw.json` beside `volume.raw` describes the headerless file
// (docs/io.md "Raw sidecar"). Strict like scene files: unknown keys and wrong types are
// errors naming the sidecar and the key.
#pragma once

#include <filesystem>
#include <optional>
#include <string_view>

#include "io/raw_reader.hpp"

namespace voltra::io {

// `<raw>.json` when it exists, else nothing.
std::optional<std::filesystem::path> findRawSidecar(const std::filesystem::path& raw);

// Parses sidecar text; `sidecar` names it in errors, `raw` becomes info.file.
RawVolumeInfo parseRawSidecar(std::string_view text, const std::filesystem::path& sidecar,
                              const std::filesystem::path& raw);
RawVolumeInfo readRawSidecar(const std::filesystem::path& sidecar, const std::filesystem::path& raw);

}  // namespace voltra::io
