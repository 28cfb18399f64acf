#include "print/tile.hpp"

#include "print/tile_png.hpp"
#include "print/tile_raster.hpp"
#include "print/tile_scene.hpp"
#include "print/tile_tiff.hpp"
#include "print/tile_vector.hpp"

namespace tessera::print {

namespace {

std::filesystem::path with_suffix(std::filesystem::path stem, const char* ext) {
    stem += ext;
    return stem;
}

}  // namespace

void write_tile(const TileSpec& spec, const std::vector<TileClass>& classes, const std::vector<Placement>& placements,
                const std::filesystem::path& stem, const std::vector<TileFormat>& formats) {
    for (TileFormat f : formats)
        if (f == TileFormat::Png || f == TileFormat::Tiff) check_raster_size(spec);
    const Scene scene = layout_tile(spec, classes, placements);
    const std::vector<ElementRenderer> renderers = open_renderers(classes);
    for (TileFormat f : formats) {
        switch (f) {
            case TileFormat::Pdf: write_pdf(with_suffix(stem, ".pdf"), scene, renderers); break;
            case TileFormat::Svg: write_svg(with_suffix(stem, ".svg"), scene, renderers); break;
            case TileFormat::Png: write_png(with_suffix(stem, ".png"), rasterise(scene, renderers, spec)); break;
            case TileFormat::Tiff: write_tiff(with_suffix(stem, ".tiff"), rasterise(scene, renderers, spec)); break;
        }
    }
}

}  // namespace tessera::print
