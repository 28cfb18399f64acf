#include "print/tile_png.hpp"

#include "core/png.hpp"

namespace tessera::print {

void write_png(const std::filesystem::path& path, const Raster& r, const Provenance& provenance) {
    PngOptions options{r.dpi, {}, {}};
    if (!provenance.empty()) options.text = provenance.fields();
    tessera::write_png(path, PngRows{r.width, r.height, r.channels, band_rows(r), r.fill}, options);
}

}  // namespace tessera::print
