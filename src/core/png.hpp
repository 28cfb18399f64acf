// PNG reading and writing (libpng), the one place the project touches the format.
// Reading: any PNG (grey, RGB, palette; 1 to 16 bit; with or without alpha or tRNS) comes back
// as 8-bit sRGB RGBA. A gAMA chunk other than sRGB's is honoured; a file without gAMA/sRGB is
// taken as sRGB whatever its bit depth (libpng's simplified API takes a 16-bit one as linear
// light, which lightens mid-grey 112 to 175). Writing: 8-bit grey, RGB, RGBA or indexed, the resolution
// in a pHYs chunk, no time stamp or other varying chunk, so equal pixels give equal bytes.
#pragma once
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/image.hpp"

namespace tessera {

// Files declaring more pixels than this are refused before any decoding.
constexpr double kMaxPngPixels = 100e6;

// Throws tessera::Error at pos, naming the file, when it is not a readable PNG or is too big.
Image read_png(const std::filesystem::path& file, const SourcePos& pos = {});
// The same for a PNG's bytes in memory (name is the file in errors).
Image decode_png(std::string_view bytes, const std::string& name, const SourcePos& pos = {});

struct PngOptions {
    double dpi = 0;  // > 0: written as pHYs (whole pixels per metre: 300 dpi reads back as 299.9994)
    std::vector<std::pair<std::string, std::string>> text;  // tEXt chunks (keyword, Latin-1 text)
    // Not empty (at most 256 colours): the image is one channel of indices into it, written as
    // an indexed PNG at the fewest bits per pixel that hold them (1, 2, 4 or 8).
    std::vector<std::array<std::uint8_t, 3>> palette;
};

// Rows produced on demand so that rasters too big for memory stream through: fill(y0, rows,
// out) writes rows [y0, y0 + rows) of width * channels bytes each into out.
struct PngRows {
    long width = 0, height = 0;
    int channels = 4;
    long band_rows = 1;  // rows asked of fill at a time
    std::function<void(long y0, long rows, std::uint8_t* out)> fill;
};

// Encoded PNG bytes of an image.
std::string png_bytes(const Image& image, const PngOptions& options = {});
// Writes path atomically.
void write_png(const std::filesystem::path& path, const Image& image, const PngOptions& options = {});
void write_png(const std::filesystem::path& path, const PngRows& rows, const PngOptions& options = {});

}  // namespace tessera
