// Vector tile outputs through Cairo's PDF and SVG surfaces: the elements stay vector (librsvg
// draws paths into them; only SVG filters come out rasterised). Page size in points
// (mm / 25.4 * 72), user space in millimetres.
#pragma once
#include <filesystem>

#include "print/tile_scene.hpp"

namespace tessera::print {

// Both write atomically and deterministically: the PDF carries a fixed creation date.
void write_pdf(const std::filesystem::path& path, const Scene& scene, const std::vector<ElementRenderer>& renderers);
void write_svg(const std::filesystem::path& path, const Scene& scene, const std::vector<ElementRenderer>& renderers);

}  // namespace tessera::print
