#include "print/tile_tiff.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <thread>
#include <tiffio.h>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/parallel.hpp"
#include "print/provenance.hpp"

namespace tessera::print {

namespace {

struct TiffCloser {
    void operator()(TIFF* t) const { TIFFClose(t); }
};

// Rows per strip: about 64 KiB, the size TIFF readers are tuned for.
std::uint32_t strip_rows(long width, int channels) {
    return std::uint32_t(std::max(1L, 65536L / (width * channels)));
}

}  // namespace

void write_tiff(const std::filesystem::path& path, const Raster& r, const TiffOptions& options) {
    const bool cmyk = options.cmyk != nullptr;
    const int channels = cmyk ? 4 : r.channels;  // in the file
    const std::string icc = cmyk ? options.cmyk->icc_bytes() : srgb_icc_bytes();
    AtomicOutput out(path);
    {
        // "w8" would be BigTIFF; classic TIFF holds up to 4 GiB, beyond the raster limits.
        std::unique_ptr<TIFF, TiffCloser> t(TIFFOpen(out.temp().c_str(), "w"));
        if (!t) throw std::runtime_error("cannot write " + out.temp().string());
        TIFF* tif = t.get();
        TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, std::uint32_t(r.width));
        TIFFSetField(tif, TIFFTAG_IMAGELENGTH, std::uint32_t(r.height));
        TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, std::uint16_t(channels));
        TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, std::uint16_t(8));
        TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, cmyk ? PHOTOMETRIC_SEPARATED : PHOTOMETRIC_RGB);
        if (cmyk) TIFFSetField(tif, TIFFTAG_INKSET, INKSET_CMYK);
        TIFFSetField(tif, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
        TIFFSetField(tif, TIFFTAG_ORIENTATION, ORIENTATION_TOPLEFT);
        TIFFSetField(tif, TIFFTAG_COMPRESSION, COMPRESSION_LZW);
        TIFFSetField(tif, TIFFTAG_PREDICTOR, PREDICTOR_HORIZONTAL);
        TIFFSetField(tif, TIFFTAG_ROWSPERSTRIP, strip_rows(r.width, channels));
        TIFFSetField(tif, TIFFTAG_RESOLUTIONUNIT, RESUNIT_INCH);
        TIFFSetField(tif, TIFFTAG_XRESOLUTION, float(r.dpi));
        TIFFSetField(tif, TIFFTAG_YRESOLUTION, float(r.dpi));
        TIFFSetField(tif, TIFFTAG_SOFTWARE, kSoftware);
        if (!options.description.empty()) TIFFSetField(tif, TIFFTAG_IMAGEDESCRIPTION, options.description.c_str());
        TIFFSetField(tif, TIFFTAG_ICCPROFILE, std::uint32_t(icc.size()), icc.data());
        if (channels == 4 && !cmyk) {
            const std::uint16_t extra[] = {EXTRASAMPLE_UNASSALPHA};
            TIFFSetField(tif, TIFFTAG_EXTRASAMPLES, std::uint16_t(1), extra);
        }
        // Two bands in flight: libtiff compresses one (its LZW runs on one core) while the next
        // is drawn and separated on the others. Scanlines go out in order: the same file.
        const long step = band_rows(r);
        struct Band {
            std::vector<std::uint8_t> pixels, separated;
            long y0 = 0, rows = 0;
        };
        Band bands[2];
        for (Band& b : bands) {
            b.pixels.resize(static_cast<std::size_t>(step * r.width * r.channels));
            b.separated.resize(cmyk ? static_cast<std::size_t>(step * r.width * 4) : 0);
        }
        const auto prepare = [&](Band& b, long y0) {
            b.y0 = y0;
            b.rows = std::max(0L, std::min(step, r.height - y0));
            if (b.rows == 0) return;
            r.fill(y0, b.rows, b.pixels.data());
            if (cmyk) {  // per pixel, so the split over threads never changes a byte
                const long pixels = b.rows * r.width, parts = 16;
                parallel_for(int(parts), int(std::max(1u, std::thread::hardware_concurrency())), [&](int i) {
                    const long a0 = pixels * i / parts, a1 = pixels * (i + 1) / parts;
                    options.cmyk->apply(b.pixels.data() + a0 * r.channels, r.channels, a1 - a0, b.separated.data() + a0 * 4);
                });
            }
        };
        const auto write = [&](const Band& b) {
            const std::uint8_t* rows = cmyk ? b.separated.data() : b.pixels.data();
            for (long y = 0; y < b.rows; ++y)
                if (TIFFWriteScanline(tif, const_cast<std::uint8_t*>(rows) + y * r.width * channels, std::uint32_t(b.y0 + y), 0) < 0)
                    throw std::runtime_error("libtiff failed writing " + path.string());
        };
        prepare(bands[0], 0);
        for (int now = 0; bands[now].rows > 0; now = 1 - now)
            parallel_for(2, 2, [&](int i) {
                if (i == 0) write(bands[now]);
                else prepare(bands[1 - now], bands[now].y0 + step);
            });
        if (!TIFFFlush(tif)) throw std::runtime_error("libtiff failed writing " + path.string());
    }
    out.commit();
}

}  // namespace tessera::print
