#include "print/element.hpp"

#include <algorithm>
#include <cairo.h>
#include <cmath>
#include <fstream>
#include <librsvg/rsvg.h>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "core/error.hpp"
#include "print/tile_cairo.hpp"

namespace tessera::print {

namespace fs = std::filesystem;

namespace {

// Elements are small clip-art files; a limit keeps a stray multi-gigabyte file from being
// read into memory whole.
constexpr std::uintmax_t kMaxSvgBytes = 32u << 20;

[[noreturn]] void fail(const fs::path& path, const std::string& why) {
    throw Error("cannot read SVG: " + why, SourcePos{path.string()});
}

std::string take_message(GError* err) {
    std::string m = err ? err->message : "unknown librsvg error";
    if (err) g_error_free(err);
    return m;
}

// No base file: librsvg then resolves no href except data: URLs (see the header).
RsvgHandle* open_handle(const std::string& bytes, const fs::path& path) {
    GInputStream* in = g_memory_input_stream_new_from_data(bytes.data(), static_cast<gssize>(bytes.size()), nullptr);
    GError* err = nullptr;
    RsvgHandle* h = rsvg_handle_new_from_stream_sync(in, nullptr, RSVG_HANDLE_FLAGS_NONE, nullptr, &err);
    g_object_unref(in);
    if (!h) fail(path, take_message(err));
    rsvg_handle_set_dpi(h, 96.0);
    return h;
}

std::string read_bytes(const fs::path& path) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) fail(path, fs::exists(path, ec) ? "not a regular file" : "no such file");
    if (fs::file_size(path, ec) > kMaxSvgBytes) fail(path, "larger than 32 MiB");
    std::ifstream f(path, std::ios::binary);
    std::ostringstream s;
    s << f.rdbuf();
    if (!f) fail(path, "cannot be read");
    return s.str();
}

bool positive_finite(double v) { return std::isfinite(v) && v > 0; }

}  // namespace

ElementRenderer::ElementRenderer(const Element& e)
    : source_(e.source), handle_(e.svg ? open_handle(*e.svg, e.source) : throw std::invalid_argument("element not loaded")) {}

ElementRenderer::~ElementRenderer() {
    if (handle_) g_object_unref(handle_);
}

ElementRenderer::ElementRenderer(ElementRenderer&& o) noexcept
    : source_(std::move(o.source_)), handle_(std::exchange(o.handle_, nullptr)) {}

void ElementRenderer::draw(cairo_t* cr, BoxSize box) const {
    const RsvgRectangle viewport{0, 0, box.width, box.height};
    GError* err = nullptr;
    if (!rsvg_handle_render_document(handle_, cr, &viewport, &err)) fail(source_, take_message(err));
}

BoxSize element_box(const Element& e, double size) {
    return e.width >= e.height ? BoxSize{size, size * e.height / e.width} : BoxSize{size * e.width / e.height, size};
}

Element load_element(const fs::path& path) {
    Element e;
    e.source = path;
    e.svg = std::make_shared<const std::string>(read_bytes(path));
    const ElementRenderer renderer(e);
    // The document's own width and height win (render_document fits them into the
    // viewport); without absolute ones its viewBox gives the aspect.
    double w = 0, h = 0;
    gboolean has_w, has_h, has_vb;
    RsvgLength lw, lh;
    RsvgRectangle vb;
    const bool sized = rsvg_handle_get_intrinsic_size_in_pixels(renderer.handle(), &w, &h);
    rsvg_handle_get_intrinsic_dimensions(renderer.handle(), &has_w, &lw, &has_h, &lh, &has_vb, &vb);
    if (sized && positive_finite(w) && positive_finite(h)) {
        e.width = w;
        e.height = h;
    } else if (has_vb && positive_finite(vb.width) && positive_finite(vb.height)) {
        e.width = vb.width;
        e.height = vb.height;
    } else {
        fail(path, "no size: give the <svg> a viewBox or absolute width and height");
    }
    if (std::max(e.width / e.height, e.height / e.width) > 1000) fail(path, "aspect ratio beyond 1000:1");

    // Render once, small, so that render-time failures surface here with the file name.
    const SurfacePtr s(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 64, 64));
    const CairoPtr cr(cairo_create(s.get()));
    renderer.draw(cr.get(), element_box(e, 64));
    return e;
}

}  // namespace tessera::print
