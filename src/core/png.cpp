#include "core/png.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <png.h>
#include <stdexcept>
#include <vector>

#include "core/atomic_file.hpp"

namespace tessera {

namespace {

// libpng reports errors by longjmp. Every function below that calls setjmp holds no C++ object
// with a destructor across a libpng call, so a jump skips nothing; the message is kept here.
struct Failure {
    char message[200] = "";
};

void on_error(png_structp png, png_const_charp message) {
    std::snprintf(static_cast<Failure*>(png_get_error_ptr(png))->message, sizeof Failure::message, "%s", message);
    png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}  // nothing on stderr

struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// ---- reading

bool read_header(png_structp png, png_infop info) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_read_info(png, info);
    return true;
}

// Transforms to 8-bit RGBA: palette and low-bit grey expanded, tRNS to alpha, grey to RGB,
// 16 bit scaled (rounded), opaque files given alpha 255.
bool set_rgba8(png_structp png, png_infop info) {
    if (setjmp(png_jmpbuf(png))) return false;
    const int type = png_get_color_type(png, info);
    if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (type == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8) png_set_expand_gray_1_2_4_to_8(png);
    const bool trns = png_get_valid(png, info, PNG_INFO_tRNS);
    if (trns) png_set_tRNS_to_alpha(png);
    if (!(type & PNG_COLOR_MASK_COLOR)) png_set_gray_to_rgb(png);
    if (png_get_bit_depth(png, info) == 16) png_set_scale_16(png);
    if (!(type & PNG_COLOR_MASK_ALPHA) && !trns) png_set_filler(png, 0xff, PNG_FILLER_AFTER);
    // Without sRGB or gAMA the file is sRGB (PNG spec: assume sRGB when unknown), at any depth.
    int intent = 0;
    double gamma = 0;
    if (!png_get_sRGB(png, info, &intent) && png_get_gAMA(png, info, &gamma) && std::abs(gamma - 1 / 2.2) > 0.005)
        png_set_gamma(png, PNG_DEFAULT_sRGB, gamma);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    return png_get_channels(png, info) == 4 && png_get_bit_depth(png, info) == 8;
}

bool read_rows(png_structp png, png_bytepp rows) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_read_image(png, rows);
    png_read_end(png, nullptr);
    return true;
}

// ---- writing

struct Sink {
    std::FILE* file = nullptr;  // or
    std::string* bytes = nullptr;
    std::string name;           // of the file, for messages
    int error = 0;              // errno of a failed write
};

void on_write(png_structp png, png_bytep data, png_size_t n) {
    Sink* sink = static_cast<Sink*>(png_get_io_ptr(png));
    if (sink->bytes)
        sink->bytes->append(reinterpret_cast<const char*>(data), n);
    else if (std::fwrite(data, 1, n, sink->file) != n)
        sink->error = errno, png_error(png, "write failed");
}
void on_flush(png_structp) {}

// Returns false on a libpng error; an exception from rows.fill is passed on.
// Everything with a destructor lives in the caller: libpng's errors longjmp out of here.
bool encode(Sink& sink, const PngRows& r, const PngOptions& options, std::vector<std::uint8_t>& band,
            std::vector<png_bytep>& rows, const std::vector<png_text>& text, const std::vector<png_color>& plte,
            Failure& failure) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &failure, on_error, on_warning);
    if (!png) return false;
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return false;
    }
    png_set_write_fn(png, &sink, on_write, on_flush);
    static const int kType[] = {0, PNG_COLOR_TYPE_GRAY, 0, PNG_COLOR_TYPE_RGB, PNG_COLOR_TYPE_RGBA};
    const std::size_t colours = options.palette.size();
    const int depth = colours == 0 ? 8 : colours <= 2 ? 1 : colours <= 4 ? 2 : colours <= 16 ? 4 : 8;
    png_set_IHDR(png, info, png_uint_32(r.width), png_uint_32(r.height), depth,
                 colours ? PNG_COLOR_TYPE_PALETTE : kType[r.channels], PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    if (colours) png_set_PLTE(png, info, const_cast<png_color*>(plte.data()), static_cast<int>(colours));
    if (options.dpi > 0) {
        const auto ppm = png_uint_32(std::lround(options.dpi / 0.0254));
        png_set_pHYs(png, info, ppm, ppm, PNG_RESOLUTION_METER);
    }
    if (!text.empty()) png_set_text(png, info, text.data(), static_cast<int>(text.size()));
    png_write_info(png, info);
    if (depth < 8) png_set_packing(png);  // one index a byte in, packed by libpng
    for (long y0 = 0; y0 < r.height; y0 += r.band_rows) {
        const long n = std::min(r.band_rows, r.height - y0);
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

void encode(Sink& sink, const PngRows& r, const PngOptions& options) {
    if (r.width < 1 || r.height < 1 || r.band_rows < 1 || !(r.channels == 1 || r.channels == 3 || r.channels == 4))
        throw std::invalid_argument("PNG writer: bad image geometry");
    if (options.palette.size() > 256 || (!options.palette.empty() && r.channels != 1))
        throw std::invalid_argument("PNG writer: a palette needs one channel of indices and at most 256 colours");
    const long step = std::min(r.band_rows, r.height);
    std::vector<std::uint8_t> band(static_cast<std::size_t>(step * r.width * r.channels));
    std::vector<png_bytep> rows(static_cast<std::size_t>(step));
    for (long i = 0; i < step; ++i) rows[i] = band.data() + i * r.width * r.channels;
    std::vector<png_text> text(options.text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        text[i].compression = PNG_TEXT_COMPRESSION_NONE;
        text[i].key = const_cast<char*>(options.text[i].first.c_str());
        text[i].text = const_cast<char*>(options.text[i].second.c_str());
    }
    std::vector<png_color> plte(options.palette.size());
    for (std::size_t i = 0; i < plte.size(); ++i) plte[i] = {options.palette[i][0], options.palette[i][1], options.palette[i][2]};
    Failure failure;
    if (!encode(sink, r, options, band, rows, text, plte, failure))
        throw std::runtime_error(sink.error ? "cannot write " + sink.name + ": " + std::strerror(sink.error)
                                            : std::string("libpng failed writing a PNG: ") + failure.message);
}

// Copied to the encoder 64 rows at a time: libpng compresses row by row, and a copy of the
// whole image was as big again (a 4096 x 4096 preview: 48 MiB).
PngRows rows_of(const Image& image) {
    const long row = long(image.width) * image.channels;
    return {image.width, image.height, image.channels, 64, [&image, row](long y0, long n, std::uint8_t* out) {
                std::copy_n(image.pixels.data() + y0 * row, n * row, out);
            }};
}

// Where a PNG's bytes come from: an open file, or a buffer in memory.
struct Source {
    std::FILE* file = nullptr;
    std::string_view bytes;
    std::size_t at = 0;
};

// Up to n bytes into out; how many there were.
std::size_t take(Source& src, png_bytep out, std::size_t n) {
    if (src.file) return std::fread(out, 1, n, src.file);
    n = std::min(n, src.bytes.size() - src.at);
    std::copy_n(src.bytes.data() + src.at, n, out);
    src.at += n;
    return n;
}

void read_source(png_structp png, png_bytep out, png_size_t n) {
    if (take(*static_cast<Source*>(png_get_io_ptr(png)), out, n) != n) png_error(png, "file ends early");
}

Image decode(Source& src, const std::string& name, const SourcePos& pos) {
    auto fail = [&](const std::string& why) { throw Error("cannot read image " + name + ": " + why, pos); };
    png_byte signature[8];
    if (take(src, signature, 8) != 8 || png_sig_cmp(signature, 0, 8) != 0) fail("not a PNG file");
    Failure failure;
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &failure, on_error, on_warning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_read_struct(&png, nullptr, nullptr);
        throw std::bad_alloc();
    }
    struct Free {
        png_structp* png;
        png_infop* info;
        ~Free() { png_destroy_read_struct(png, info, nullptr); }
    } free_png{&png, &info};
    png_set_read_fn(png, &src, read_source);
    png_set_sig_bytes(png, 8);
    auto unreadable = [&] { fail(std::string("not a readable PNG (") + failure.message + ")"); };
    if (!read_header(png, info)) unreadable();
    const double pixels = double(png_get_image_width(png, info)) * png_get_image_height(png, info);
    if (pixels > kMaxPngPixels)
        fail("declares " + std::to_string(png_get_image_width(png, info)) + "x" +
             std::to_string(png_get_image_height(png, info)) + " pixels, more than 100 megapixels");
    if (!set_rgba8(png, info)) unreadable();
    Image image(int(png_get_image_width(png, info)), int(png_get_image_height(png, info)), 4);
    std::vector<png_bytep> rows(image.height);
    for (int y = 0; y < image.height; ++y) rows[y] = image.at(0, y);
    if (!read_rows(png, rows.data())) unreadable();
    return image;
}

}  // namespace

Image read_png(const std::filesystem::path& file, const SourcePos& pos) {
    File f(std::fopen(file.string().c_str(), "rb"));
    if (!f) throw Error("cannot read image " + file.string() + ": cannot open it", pos);
    Source src{f.get(), {}, 0};
    return decode(src, file.string(), pos);
}

Image decode_png(std::string_view bytes, const std::string& name, const SourcePos& pos) {
    Source src{nullptr, bytes, 0};
    return decode(src, name, pos);
}

std::string png_bytes(const Image& image, const PngOptions& options) {
    std::string bytes;
    Sink sink{nullptr, &bytes, "", 0};
    encode(sink, rows_of(image), options);
    return bytes;
}

void write_png(const std::filesystem::path& path, const Image& image, const PngOptions& options) {
    write_png(path, rows_of(image), options);
}

void write_png(const std::filesystem::path& path, const PngRows& rows, const PngOptions& options) {
    AtomicOutput out(path);
    {
        File f(std::fopen(out.temp().c_str(), "wb"));
        if (!f) throw std::runtime_error("cannot write " + out.temp().string());
        Sink sink{f.get(), nullptr, out.temp().string(), 0};
        encode(sink, rows, options);
        if (std::fclose(f.release()) != 0)
            throw std::runtime_error("cannot write " + out.temp().string() + ": " + std::strerror(errno));
    }
    out.commit();
}

}  // namespace tessera
