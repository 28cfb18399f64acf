// Printable swatch sheet (PDF, A4, Cairo): each colour as a filled square with its hex, sRGB
// and CIELAB values under it, as text. Fixed metadata date, so the same palette gives the
// same bytes.
#include <cairo-pdf.h>

#include "print/provenance.hpp"
#include "print/swatch_export.hpp"
#include "print/swatch_sheet.hpp"
#include "print/tile_cairo.hpp"

namespace tessera::print {

namespace {
constexpr double kPt = 72 / 25.4;  // points per mm

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
}
}  // namespace

std::string encode_pdf(const std::vector<Rgb>& colors) {
    using S = SwatchSheet;
    std::string bytes;
    {
        const SurfacePtr surface(cairo_pdf_surface_create_for_stream(append, &bytes, S::kPageW * kPt, S::kPageH * kPt));
        cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE, "2000-01-01T00:00:00Z");
        cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, kSoftware);
        cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_TITLE, "Tessera palette");
        check_surface(surface.get(), "cannot create the swatch PDF");
        {
            const CairoPtr cr(cairo_create(surface.get()));
            cairo_scale(cr.get(), kPt, kPt);
            cairo_select_font_face(cr.get(), "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
            cairo_set_source_rgb(cr.get(), 0, 0, 0);
            cairo_set_font_size(cr.get(), 6);
            cairo_move_to(cr.get(), S::kMargin, S::kMargin + 5);
            cairo_show_text(cr.get(), "Tessera palette");
            cairo_set_font_size(cr.get(), 3);
            for (size_t i = 0; i < colors.size(); ++i) {
                const Rgb c = clamp01(colors[i]);
                cairo_rectangle(cr.get(), S::x(i), S::y(i), S::kSwatch, S::kSwatch);
                cairo_set_source_rgb(cr.get(), c.r, c.g, c.b);
                cairo_fill_preserve(cr.get());
                cairo_set_source_rgb(cr.get(), 0.5, 0.5, 0.5);
                cairo_set_line_width(cr.get(), 0.2);
                cairo_stroke(cr.get());
                cairo_set_source_rgb(cr.get(), 0, 0, 0);
                const std::string labels[3] = {to_hex(colors[i]), swatch_srgb_label(colors[i]), swatch_lab_label(colors[i])};
                for (int l = 0; l < 3; ++l) {
                    cairo_move_to(cr.get(), S::x(i), S::label_y(i, l));
                    cairo_show_text(cr.get(), labels[l].c_str());
                }
            }
        }
        cairo_surface_finish(surface.get());
        check_surface(surface.get(), "cannot write the swatch PDF");
    }
    return bytes;
}

}  // namespace tessera::print
