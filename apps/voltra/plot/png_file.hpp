// Writes a cairo image surface as PNG to a temporary file beside the target and renames it
// into place, so that a failed write never leaves a half-written figure.
#pragma once

#include <filesystem>

#include <cairo.h>

namespace voltra::plot {

// Throws voltra::Error naming `path` when its folder is missing, it is a folder, or cairo
// or the rename fails; the temporary is removed then.
void writePngFile(cairo_surface_t* surface, const std::filesystem::path& path);

}  // namespace voltra::plot
