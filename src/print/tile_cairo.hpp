// Owning pointers for Cairo objects, so that an exception thrown while drawing (a librsvg
// failure, a full disk) never leaks a surface or leaves a temporary file open.
#pragma once
#include <cairo.h>
#include <memory>
#include <stdexcept>
#include <string>

namespace tessera::print {

struct CairoRelease {
    void operator()(cairo_t* cr) const { cairo_destroy(cr); }
    void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
using CairoPtr = std::unique_ptr<cairo_t, CairoRelease>;
using SurfacePtr = std::unique_ptr<cairo_surface_t, CairoRelease>;

// Cairo reports failures as a sticky status; an internal failure, not bad input.
inline void check_surface(cairo_surface_t* s, const std::string& what) {
    const cairo_status_t st = cairo_surface_status(s);
    if (st != CAIRO_STATUS_SUCCESS) throw std::runtime_error(what + ": " + cairo_status_to_string(st));
}

}  // namespace tessera::print
