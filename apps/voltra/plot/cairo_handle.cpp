// Creating cairo surfaces and contexts, and turning their statuses into voltra::Error.
#include "plot/cairo_handle.hpp"

#include "core/error.hpp"

namespace voltra::plot {

void checkCairo(cairo_status_t status, std::string_view what) {
  if (status != CAIRO_STATUS_SUCCESS) fail(what, ": cairo: ", cairo_status_to_string(status));
}

CairoSurface createImageSurface(int width, int height, std::string_view what) {
  CairoSurface surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height));
  checkCairo(cairo_surface_status(surface.get()), what);
  return surface;
}

CairoContext createContext(cairo_surface_t* surface, std::string_view what) {
  CairoContext context(cairo_create(surface));
  checkCairo(cairo_status(context.get()), what);
  return context;
}

}  // namespace voltra::plot
