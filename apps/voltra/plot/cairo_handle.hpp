// Owning handles for cairo objects, and the one place where a cairo status becomes a
// voltra::Error. Only plot's own sources include this: cairo stays out of public headers.
#pragma once

#include <memory>
#include <string_view>

#include <cairo.h>

namespace voltra::plot {

struct SurfaceRelease {
  void operator()(cairo_surface_t* surface) const { cairo_surface_destroy(surface); }
};
struct ContextRelease {
  void operator()(cairo_t* context) const { cairo_destroy(context); }
};
using CairoSurface = std::unique_ptr<cairo_surface_t, SurfaceRelease>;
using CairoContext = std::unique_ptr<cairo_t, ContextRelease>;

// Throws voltra::Error "<what>: cairo: <reason>" unless `status` is success.
void checkCairo(cairo_status_t status, std::string_view what);

// An ARGB32 image surface and a context drawing on it, both checked: cairo hands back
// an inert object in an error state rather than null when creation fails.
CairoSurface createImageSurface(int width, int height, std::string_view what);
CairoContext createContext(cairo_surface_t* surface, std::string_view what);

}  // namespace voltra::plot
