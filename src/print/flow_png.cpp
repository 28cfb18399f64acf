#include "print/flow_png.hpp"

#include <algorithm>
#include <cmath>

#include "core/png.hpp"
#include "print/tile_cairo.hpp"

namespace tessera::print {

void write_flow_png(const std::filesystem::path& path, const sampler::FlowField& field,
                    const std::vector<sampler::FlowStroke>& strokes, const Provenance& provenance) {
    const double scale = kFlowPngPixels / std::max(field.width(), field.height());  // px per mm
    const int w = std::max(1, static_cast<int>(std::lround(field.width() * scale)));
    const int h = std::max(1, static_cast<int>(std::lround(field.height() * scale)));
    const SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h));
    check_surface(surface.get(), "flow picture");
    {
        const CairoPtr cr(cairo_create(surface.get()));
        cairo_set_source_rgb(cr.get(), 1, 1, 1);
        cairo_paint(cr.get());
        cairo_set_line_cap(cr.get(), CAIRO_LINE_CAP_ROUND);
        cairo_set_source_rgb(cr.get(), 0.75, 0.75, 0.75);
        cairo_set_line_width(cr.get(), 4);
        for (const auto& s : strokes) {
            for (std::size_t i = 0; i < s.points.size(); ++i)
                (i ? cairo_line_to : cairo_move_to)(cr.get(), s.points[i].x * scale, s.points[i].y * scale);
            cairo_stroke(cr.get());
        }
        const double cell = 24;  // px between arrows
        cairo_set_source_rgb(cr.get(), 0.1, 0.2, 0.5);
        cairo_set_line_width(cr.get(), 1.5);
        for (double y = cell / 2; y < h; y += cell)
            for (double x = cell / 2; x < w; x += cell) {
                const sampler::Vec2 d = field.at({x / scale, y / scale});
                const double len = 0.4 * cell, hx = x + d.x * len, hy = y + d.y * len;
                cairo_move_to(cr.get(), x - d.x * len, y - d.y * len);
                cairo_line_to(cr.get(), hx, hy);
                // Head: two short strokes turned back by 150 degrees.
                for (const double turn : {2.618, -2.618}) {
                    const double c = std::cos(turn), s = std::sin(turn);
                    cairo_move_to(cr.get(), hx, hy);
                    cairo_line_to(cr.get(), hx + 0.4 * len * (c * d.x - s * d.y), hy + 0.4 * len * (s * d.x + c * d.y));
                }
                cairo_stroke(cr.get());
            }
    }
    write_png(path, rgb_image(surface.get()), PngOptions{0, provenance.fields(), {}});
}

}  // namespace tessera::print
