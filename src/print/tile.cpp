#include "print/tile.hpp"

#include <algorithm>

#include "core/atomic_file.hpp"
#include "core/json.hpp"
#include "print/icc.hpp"
#include "print/pdf_finish.hpp"
#include "print/sheet_pdf.hpp"
#include "print/sheet.hpp"
#include "print/tile_png.hpp"
#include "print/tile_raster.hpp"
#include "print/tile_scene.hpp"
#include "print/tile_tiff.hpp"
#include "print/tile_vector.hpp"

namespace tessera::print {

std::string extension(TileFormat f) { return std::string(".") + name_of(kTileFormatNames, f); }

std::vector<std::string> sheet_outputs(const PrintSettings& print, const std::vector<TileFormat>& formats) {
    std::vector<std::string> out;
    if (!print.sheet) return out;
    for (const SheetPart& part : sheet_parts(*print.sheet, 1))
        for (const TileFormat f : formats)
            if (f != TileFormat::Svg) out.push_back(part.suffix + extension(f));
    if (!out.empty()) out.push_back(".report.json");
    return out;
}

namespace {

bool is_raster(TileFormat f) { return f == TileFormat::Png || f == TileFormat::Tiff; }

// A tile raster held in memory is read by more than one output (PNG, TIFF, the sheet) when it
// is at most this large; above, each output draws it again band by band.
constexpr double kHeldRasterBytes = 512.0 * (1 << 20);

Image hold(const Raster& r) {
    Image image(int(r.width), int(r.height), r.channels);
    r.fill(0, r.height, image.pixels.data());
    return image;
}

// A raster that reads image (which must outlive it).
Raster held_raster(const Image& image, double dpi) {
    Raster r;
    r.width = image.width, r.height = image.height, r.channels = image.channels, r.dpi = dpi;
    r.fill = [&image](long y0, long rows, std::uint8_t* out) {
        const std::size_t row = std::size_t(image.width) * std::size_t(image.channels);
        std::copy_n(image.pixels.data() + std::size_t(y0) * row, std::size_t(rows) * row, out);
    };
    return r;
}

// The tile's PDF once, as a form XObject stepped over the sheet.
void write_sheet_pdf(const TileSpec& spec, const std::string& tile_pdf, const SheetPart& part,
                     const std::filesystem::path& file, const PrintSettings& print) {
    const sampler::Repeat r = sampler::make_repeat(spec.repeat, spec.width_mm, spec.height_mm);
    SheetPdfLayout l;
    l.tile_width = spec.width_mm, l.tile_height = spec.height_mm;
    l.drop = r.u.y, l.brick = r.v.x;
    l.trim_width = print.sheet->width_mm, l.trim_height = print.sheet->length_mm;
    l.bleed = print.bleed_mm, l.margin = print.marks ? kMarkMarginMm : 0, l.marks = print.marks;
    l.offset = part.offset_mm, l.label = part.label;
    const SheetPdf s = sheet_pdf(tile_pdf, l);
    write_file_atomic(file, finish_pdf(s.bytes, print, {part.label.empty() ? "sheet" : part.label, s.trim, s.bleed}));
}

void write_sheet_report(const TileSpec& spec, const PrintSettings& print, const SheetGeometry& g, RasterSize tile,
                        const std::filesystem::path& stem) {
    const std::string warning = repeat_fit_warning(print.sheet->width_mm, spec.width_mm);
    JsonWriter w(1);  // one line per top-level key
    w.begin_object().key("sheet").begin_object().key("width_mm").number(print.sheet->width_mm);
    w.key("length_mm").number(print.sheet->length_mm).key("bleed_mm").number(print.bleed_mm).key("marks").boolean(print.marks);
    w.key("repeat").string(spec.repeat.kind).key("repeats_across").number(print.sheet->width_mm / spec.width_mm, 6);
    w.key("tile_px").begin_array().integer(tile.width).integer(tile.height).end_array();
    w.key("sheet_px").begin_array().integer(g.width()).integer(g.height()).end_array();
    w.key("trim_px").begin_array().integer(g.trim_width).integer(g.trim_height).end_array();
    w.key("trim_origin_px").integer(g.margin + g.bleed).end_object().key("panels").begin_array();
    for (const SheetPart& part : sheet_parts(*print.sheet, spec.dpi))
        if (!part.label.empty())
            w.begin_object().key("file").string(stem.filename().string() + part.suffix).key("offset_mm").number(part.offset_mm)
                .key("offset_px").integer(part.offset_px).end_object();
    w.end_array().key("warnings").strings(warning.empty() ? std::vector<std::string>{} : std::vector<std::string>{warning});
    if (!print.provenance.empty()) provenance_json(w.key("provenance"), print.provenance);
    std::filesystem::path report = stem;
    report += ".report.json";
    write_file_atomic(report, w.end_object().str() + "\n");
}

// Every file of the sheet (or panels): vector from the tile's PDF, raster from the tile's
// raster (held in memory; given when a raster format is asked for), stepped over the sheet band
// by band.
void write_sheet(const TileSpec& spec, const Image* tile_raster, const std::filesystem::path& stem,
                 const std::vector<TileFormat>& formats, const PrintSettings& print, const TiffOptions& tiff,
                 const std::string& tile_pdf) {
    const std::vector<SheetPart> parts = sheet_parts(*print.sheet, spec.dpi);
    const auto file_of = [&](const SheetPart& part, TileFormat f) {
        std::filesystem::path file = stem;
        file += part.suffix + extension(f);
        return file;
    };
    if (!tile_pdf.empty())
        for (const SheetPart& part : parts) write_sheet_pdf(spec, tile_pdf, part, file_of(part, TileFormat::Pdf), print);
    SheetGeometry g = sheet_geometry(*print.sheet, print.bleed_mm, print.marks, spec.dpi);
    if (!tile_raster) return write_sheet_report(spec, print, g, raster_size(spec), stem);
    const Image& tile = *tile_raster;
    for (const SheetPart& part : parts) {
        g.offset = part.offset_px;
        const Raster sheet = sheet_raster(tile, *sheet_shift(spec, tile.width, tile.height), g, print.marks, spec.dpi, part.label);
        TiffOptions options = tiff;
        if (!part.label.empty()) options.description += "; " + part.label;
        for (const TileFormat f : formats) {
            if (f == TileFormat::Tiff) write_tiff(file_of(part, f), sheet, options);
            if (f == TileFormat::Png) write_png(file_of(part, f), sheet, print.provenance);
        }
    }
    write_sheet_report(spec, print, g, {tile.width, tile.height}, stem);
}

}  // namespace

void write_tile(const TileSpec& spec, const std::vector<TileClass>& classes, const std::vector<Placement>& placements,
                const std::filesystem::path& stem, const std::vector<TileFormat>& formats, const PrintSettings& print) {
    for (TileFormat f : formats)
        if (f == TileFormat::Png || f == TileFormat::Tiff) check_raster_size(spec);
    const Scene scene = layout_tile(spec, classes, placements);
    std::optional<CmykTransform> cmyk;
    if (print.color == ColorSpace::Cmyk) cmyk.emplace(print);
    TiffOptions tiff;
    tiff.cmyk = cmyk ? &*cmyk : nullptr;
    if (!print.provenance.empty()) tiff.description = print.provenance.text();
    // One rasterisation for every raster output: drawn once, held when the sheet reads it or
    // more than one output does and it fits, else drawn band by band for each.
    const bool sheet = !sheet_outputs(print, formats).empty();
    const long rasters = std::count_if(formats.begin(), formats.end(), is_raster);
    std::optional<Raster> raster;
    if (rasters > 0) raster = rasterise(scene, spec);
    std::optional<Image> held;
    if (rasters > 0 && (sheet || (rasters > 1 && double(raster->width) * double(raster->height) * raster->channels <=
                                                     kHeldRasterBytes))) {
        held = hold(*raster);
        raster = held_raster(*held, spec.dpi);
    }
    std::string tile_pdf;  // Cairo's, for the sheet
    for (TileFormat f : formats) {
        std::filesystem::path file = stem;
        file += extension(f);
        switch (f) {
            case TileFormat::Pdf:
                tile_pdf = pdf_bytes(scene);
                write_file_atomic(file, finish_pdf(tile_pdf, print, {"tile", {}, {}}));
                break;
            case TileFormat::Svg: write_svg(file, scene, print.provenance); break;
            case TileFormat::Png: write_png(file, *raster, print.provenance); break;
            case TileFormat::Tiff: write_tiff(file, *raster, tiff); break;
        }
    }
    if (sheet) write_sheet(spec, held ? &*held : nullptr, stem, formats, print, tiff, tile_pdf);
}

void write_tile(const TileSpec& spec, const std::vector<TileClass>& classes, const std::vector<Placement>& placements,
                const std::filesystem::path& stem, const std::vector<TileFormat>& formats) {
    write_tile(spec, classes, placements, stem, formats, PrintSettings{});
}

void write_preview(const TileSpec& spec, const std::vector<TileClass>& classes,
                   const std::vector<Placement>& placements, const std::filesystem::path& path,
                   const Provenance& provenance) {
    const Scene scene = layout_tile(spec, classes, placements, 3);
    TileSpec big = spec;
    big.width_mm = scene.width, big.height_mm = scene.height;
    big.dpi = std::min(spec.dpi, kPreviewPixels / (std::max(scene.width, scene.height) / 25.4));
    write_png(path, rasterise(scene, big), provenance);
}

}  // namespace tessera::print
