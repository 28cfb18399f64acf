#include <catch2/catch.hpp>
#include <cstdio>
#include <png.h>

#include "core/png.hpp"
#include "support.hpp"

using namespace tessera;
namespace fs = std::filesystem;

namespace {

// Writes a PNG of any libpng type straight from raw rows (the reader under test must not be
// its own witness). gamma > 0 adds a gAMA chunk; palette/trns describe a palette image.
struct RawPng {
    int width = 0, height = 0, bit_depth = 8, color_type = PNG_COLOR_TYPE_GRAY;
    std::vector<std::uint8_t> data;  // rows packed as the PNG stores them (16 bit: big-endian)
    double gamma = 0;
    std::vector<png_color> palette;
    std::vector<png_byte> trns;
};

void write_raw(const fs::path& path, const RawPng& p, bool header_only = false) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    REQUIRE(f);
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    png_init_io(png, f);
    png_set_IHDR(png, info, p.width, p.height, p.bit_depth, p.color_type, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (p.gamma > 0) png_set_gAMA(png, info, p.gamma);
    if (!p.palette.empty()) png_set_PLTE(png, info, p.palette.data(), int(p.palette.size()));
    if (!p.trns.empty()) png_set_tRNS(png, info, p.trns.data(), int(p.trns.size()), nullptr);
    png_write_info(png, info);
    if (header_only) {  // a token IDAT so that the header reads whole
        png_byte junk[4] = {1, 2, 3, 4};
        png_write_chunk(png, reinterpret_cast<png_const_bytep>("IDAT"), junk, 4);
    } else {
        const std::size_t row = p.data.size() / p.height;
        for (int y = 0; y < p.height; ++y) png_write_row(png, p.data.data() + y * row);
        png_write_end(png, info);
    }
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
}

std::vector<std::uint8_t> px(const Image& im, int x, int y) { return {im.at(x, y), im.at(x, y) + im.channels}; }

}  // namespace

TEST_CASE("a 16-bit PNG without gAMA or sRGB is read as sRGB, not as linear light", "[core][png]") {
    test::TempDir dir;
    RawPng p;
    p.width = 4, p.height = 3, p.bit_depth = 16;
    for (int i = 0; i < 12; ++i) p.data.insert(p.data.end(), {112, 112});  // 112 * 257: grey 112 exactly
    write_raw(dir.path / "grey16.png", p);
    const Image im = read_png(dir.path / "grey16.png");
    REQUIRE(im.width == 4);
    REQUIRE(im.height == 3);
    REQUIRE(im.channels == 4);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 4; ++x) CHECK(px(im, x, y) == std::vector<std::uint8_t>{112, 112, 112, 255});
}

TEST_CASE("16-bit RGBA is scaled to 8 bit with rounding", "[core][png]") {
    test::TempDir dir;
    RawPng p;
    p.width = 1, p.height = 1, p.bit_depth = 16, p.color_type = PNG_COLOR_TYPE_RGBA;
    p.data = {0xff, 0xff, 0x80, 0x00, 0x00, 0x7f, 0x12, 0x34};  // 65535, 32768, 127, 4660
    write_raw(dir.path / "rgba16.png", p);
    CHECK(px(read_png(dir.path / "rgba16.png"), 0, 0) == std::vector<std::uint8_t>{255, 128, 0, 18});
}

TEST_CASE("palette, low-bit grey and grey+alpha PNGs come back as exact RGBA", "[core][png]") {
    test::TempDir dir;
    RawPng pal;
    pal.width = 3, pal.height = 1, pal.color_type = PNG_COLOR_TYPE_PALETTE;
    pal.palette = {{0x1E, 0x89, 0x21}, {0x16, 0x46, 0xAE}, {0xEA, 0xCA, 0x08}};
    pal.trns = {255, 0};
    pal.data = {2, 1, 0};
    write_raw(dir.path / "pal.png", pal);
    const Image a = read_png(dir.path / "pal.png");
    CHECK(px(a, 0, 0) == std::vector<std::uint8_t>{0xEA, 0xCA, 0x08, 255});
    CHECK(px(a, 1, 0) == std::vector<std::uint8_t>{0x16, 0x46, 0xAE, 0});
    CHECK(px(a, 2, 0) == std::vector<std::uint8_t>{0x1E, 0x89, 0x21, 255});

    RawPng bits;
    bits.width = 8, bits.height = 1, bits.bit_depth = 1;
    bits.data = {0b10100000};
    write_raw(dir.path / "bits.png", bits);
    const Image b = read_png(dir.path / "bits.png");
    CHECK(px(b, 0, 0) == std::vector<std::uint8_t>{255, 255, 255, 255});
    CHECK(px(b, 1, 0) == std::vector<std::uint8_t>{0, 0, 0, 255});
    CHECK(px(b, 2, 0) == std::vector<std::uint8_t>{255, 255, 255, 255});

    RawPng ga;
    ga.width = 1, ga.height = 1, ga.color_type = PNG_COLOR_TYPE_GRAY_ALPHA;
    ga.data = {90, 40};
    write_raw(dir.path / "ga.png", ga);
    CHECK(px(read_png(dir.path / "ga.png"), 0, 0) == std::vector<std::uint8_t>{90, 90, 90, 40});
}

TEST_CASE("a gAMA of 1.0 (linear light) is converted to sRGB", "[core][png]") {
    test::TempDir dir;
    RawPng p;
    p.width = 1, p.height = 1, p.gamma = 1.0;
    p.data = {128};
    write_raw(dir.path / "linear.png", p);
    const int v = read_png(dir.path / "linear.png").at(0, 0)[0];
    CHECK(v >= 185);  // 255 * (128/255)^(1/2.2) = 186.1
    CHECK(v <= 188);
}

TEST_CASE("written PNGs read back exactly, carry the dpi and no varying chunk", "[core][png]") {
    test::TempDir dir;
    for (const int channels : {1, 3, 4}) {
        Image im(5, 4, channels);
        for (std::size_t i = 0; i < im.pixels.size(); ++i) im.pixels[i] = std::uint8_t(i * 37 + 11);
        const fs::path file = dir.path / ("c" + std::to_string(channels) + ".png");
        write_png(file, im, PngOptions{300});
        const std::string bytes = test::read_file(file);
        CHECK(bytes == png_bytes(im, PngOptions{300}));
        CHECK(bytes.find("pHYs") != std::string::npos);
        CHECK(bytes.find("tIME") == std::string::npos);
        CHECK(png_bytes(im).find("pHYs") == std::string::npos);
        const Image back = read_png(file);
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 5; ++x) {
                const std::uint8_t* p = im.at(x, y);
                const std::vector<std::uint8_t> want =
                    channels == 1   ? std::vector<std::uint8_t>{p[0], p[0], p[0], 255}
                    : channels == 3 ? std::vector<std::uint8_t>{p[0], p[1], p[2], 255}
                                    : std::vector<std::uint8_t>{p[0], p[1], p[2], p[3]};
                CHECK(px(back, x, y) == want);
            }
        // pHYs read back by libpng itself.
        std::FILE* f = std::fopen(file.c_str(), "rb");
        png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
        png_infop info = png_create_info_struct(png);
        png_init_io(png, f);
        png_read_info(png, info);
        CHECK(png_get_x_pixels_per_meter(png, info) == 11811);
        png_destroy_read_struct(&png, &info, nullptr);
        std::fclose(f);
    }
}

TEST_CASE("indexed PNGs are written at the fewest bits per pixel and read back as their colours", "[core][png]") {
    for (const std::size_t colours : {2u, 3u, 8u, 16u, 17u, 256u}) {
        INFO(colours << " colours");
        PngOptions options;
        for (std::size_t i = 0; i < colours; ++i)
            options.palette.push_back({std::uint8_t(i), std::uint8_t(255 - i), std::uint8_t(i * 7)});
        Image im(13, 3, 1);  // 13: rows that end inside a byte at 1, 2 and 4 bits
        for (std::size_t i = 0; i < im.pixels.size(); ++i) im.pixels[i] = std::uint8_t((i * 5) % colours);
        const std::string bytes = png_bytes(im, options);
        // IHDR: bit depth at byte 24, colour type (3: indexed) at byte 25.
        const int depth = colours <= 2 ? 1 : colours <= 4 ? 2 : colours <= 16 ? 4 : 8;
        CHECK(int(std::uint8_t(bytes[24])) == depth);
        CHECK(int(std::uint8_t(bytes[25])) == 3);
        const Image back = decode_png(bytes, "indexed.png");
        for (std::size_t i = 0; i < im.pixels.size(); ++i) {
            const auto& want = options.palette[im.pixels[i]];
            CHECK(back.pixels[4 * i] == want[0]);
            CHECK(back.pixels[4 * i + 1] == want[1]);
            CHECK(back.pixels[4 * i + 2] == want[2]);
            CHECK(back.pixels[4 * i + 3] == 255);
        }
    }
    PngOptions too_many;
    too_many.palette.resize(257);
    CHECK_THROWS_AS(png_bytes(Image(2, 2, 1), too_many), std::invalid_argument);
    PngOptions two;
    two.palette.resize(2);
    CHECK_THROWS_AS(png_bytes(Image(2, 2, 3), two), std::invalid_argument);
}

TEST_CASE("bad PNGs are refused with one clear error naming the file", "[core][png]") {
    test::TempDir dir;
    test::write_file(dir.path / "text.png", "hello, not a png");
    CHECK_THROWS_WITH(read_png(dir.path / "text.png", {"job.toml", 3, 9}),
                      Catch::Contains("text.png") && Catch::Contains("not a PNG"));
    try {
        read_png(dir.path / "text.png", {"job.toml", 3, 9});
    } catch (const Error& e) {
        CHECK(e.pos().line == 3);
    }

    Image im(6, 6, 3);
    std::string bytes = png_bytes(im);
    test::write_file(dir.path / "cut.png", bytes.substr(0, bytes.size() - 20));
    CHECK_THROWS_WITH(read_png(dir.path / "cut.png"), Catch::Contains("not a readable PNG"));

    // A header declaring 20000 x 20000 pixels and no real pixel data: refused before decoding.
    RawPng huge;
    huge.width = 20000, huge.height = 20000;
    write_raw(dir.path / "huge.png", huge, true);
    CHECK_THROWS_WITH(read_png(dir.path / "huge.png"), Catch::Contains("20000x20000") && Catch::Contains("100 megapixels"));
    CHECK_THROWS_AS(read_png(dir.path / "missing.png"), Error);
}

TEST_CASE("a decompression bomb, a small file of a huge image, is refused before decoding", "[core][png]") {
    test::TempDir dir;
    // 1-bit grey, 16000 x 16000 zeros: 256 megapixels (1 GiB as RGBA) in a file of tens of KiB.
    RawPng bomb;
    bomb.width = bomb.height = 16000;
    bomb.bit_depth = 1;
    bomb.data.assign(std::size_t(2000) * 16000, 0);
    write_raw(dir.path / "bomb.png", bomb);
    CHECK(fs::file_size(dir.path / "bomb.png") < 200000);
    CHECK_THROWS_WITH(read_png(dir.path / "bomb.png"), Catch::Contains("16000x16000") && Catch::Contains("100 megapixels"));
    const std::string bytes = test::read_file(dir.path / "bomb.png");
    CHECK_THROWS_WITH(decode_png(bytes, "bomb.png"), Catch::Contains("bomb.png") && Catch::Contains("100 megapixels"));
}

TEST_CASE("a PNG in memory decodes as the file does, and a cut one is refused", "[core][png]") {
    test::TempDir dir;
    Image im(7, 5, 4);
    for (std::size_t i = 0; i < im.pixels.size(); ++i) im.pixels[i] = static_cast<std::uint8_t>(i * 37);
    write_png(dir.path / "a.png", im);
    const std::string bytes = test::read_file(dir.path / "a.png");
    const Image from_file = read_png(dir.path / "a.png"), from_memory = decode_png(bytes, "a.png");
    CHECK(from_memory.width == 7);
    CHECK(from_memory.pixels == from_file.pixels);
    CHECK(from_memory.pixels == im.pixels);
    for (const std::size_t cut : {std::size_t(0), std::size_t(7), std::size_t(30), bytes.size() - 20})
        CHECK_THROWS_AS(decode_png(bytes.substr(0, cut), "a.png"), Error);
}
