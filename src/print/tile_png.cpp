#include "print/tile_png.hpp"

#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <memory>
#include <png.h>
#include <stdexcept>
#include <vector>

#include "core/atomic_file.hpp"

namespace tessera::print {

namespace {

struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};

// libpng reports errors by longjmp; this frame holds no C++ objects with destructors, so
// the jump skips nothing. Returns false on a libpng error.
bool encode(std::FILE* f, const Raster& r, std::vector<std::uint8_t>& band, std::vector<png_bytep>& rows) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    if (!png) return false;
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return false;
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, png_uint_32(r.width), png_uint_32(r.height), 8,
                 r.channels == 4 ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    const auto ppm = png_uint_32(std::lround(r.dpi / 0.0254));
    png_set_pHYs(png, info, ppm, ppm, PNG_RESOLUTION_METER);
    png_write_info(png, info);
    const long step = band_rows(r);
    for (long y0 = 0; y0 < r.height; y0 += step) {
        const long n = std::min(step, r.height - y0);
        try {
            r.fill(y0, n, band.data());
        } catch (...) {
            png_destroy_write_struct(&png, &info);
            throw;
        }
        png_write_rows(png, rows.data(), png_uint_32(n));
    }
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return true;
}

}  // namespace

void write_png(const std::filesystem::path& path, const Raster& r) {
    AtomicOutput out(path);
    const long step = band_rows(r);
    std::vector<std::uint8_t> band(static_cast<std::size_t>(step * r.width * r.channels));
    std::vector<png_bytep> rows(static_cast<std::size_t>(step));
    for (long i = 0; i < step; ++i) rows[i] = band.data() + i * r.width * r.channels;
    {
        std::unique_ptr<std::FILE, FileCloser> f(std::fopen(out.temp().c_str(), "wb"));
        if (!f) throw std::runtime_error("cannot write " + out.temp().string());
        if (!encode(f.get(), r, band, rows)) throw std::runtime_error("libpng failed writing " + path.string());
        if (std::fclose(f.release()) != 0) throw std::runtime_error("cannot write " + out.temp().string());
    }
    out.commit();
}

}  // namespace tessera::print
