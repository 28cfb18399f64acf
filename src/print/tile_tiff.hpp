// TIFF writer (libtiff) for a banded raster: 8-bit RGB, or RGBA with unassociated alpha,
// Deflate-compressed strips, resolution tags in pixels per inch (exact, unlike PNG's pHYs).
#pragma once
#include <filesystem>

#include "print/tile_raster.hpp"

namespace tessera::print {

// Writes the raster to path atomically; no date or software tag, so runs are identical.
void write_tiff(const std::filesystem::path& path, const Raster& raster);

}  // namespace tessera::print
