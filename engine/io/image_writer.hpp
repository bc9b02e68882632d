// Writes rendered images through OpenImageIO: PNG (8 bit), TIFF (16 bit), EXR (float,
// linear, premultiplied RGBA). Writes to a temporary file beside the target and renames
// it, so a failed write never leaves a half-written image.
#pragma once

#include <filesystem>
#include <span>

namespace voltra::io {

// Throws for an extension voltra does not write or a folder that does not exist.
void checkImagePath(const std::filesystem::path& path);

// Bits per channel of the image written at `path` (by its extension): 8, 16, or 32 (float).
int imageBits(const std::filesystem::path& path);

// `rgba`: width * height premultiplied RGBA floats, row 0 at the top.
void writeImage(const std::filesystem::path& path, int width, int height, std::span<const float> rgba);

}  // namespace voltra::io
