#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/colour.hpp"
#include "support.hpp"

using namespace tessera;

TEST_CASE("CIEDE2000 reproduces all 34 Sharma 2005 pairs to 4 decimals", "[core][colour]") {
    std::ifstream f(test::shared_dir() / "reference/ciede2000-sharma2005.csv");
    REQUIRE(f);
    std::string line;
    std::getline(f, line);  // header
    int pairs = 0;
    while (std::getline(f, line)) {
        if (line.empty()) continue;
        std::stringstream s(line);
        double v[7];
        char comma;
        for (int i = 0; i < 7; ++i) {
            s >> v[i];
            if (i < 6) s >> comma;
        }
        const Lab x{v[0], v[1], v[2]}, y{v[3], v[4], v[5]};
        INFO("pair " << pairs + 1);
        CHECK(std::fabs(ciede2000(x, y) - v[6]) < 0.5e-4);
        CHECK(std::fabs(ciede2000(y, x) - v[6]) < 0.5e-4);  // symmetric
        ++pairs;
    }
    CHECK(pairs == 34);
}

TEST_CASE("sRGB white and primaries map to the known CIELAB values", "[core][colour]") {
    const Lab white = rgb_to_lab({1, 1, 1});
    CHECK(white.L == Approx(100).margin(1e-4));
    CHECK(white.a == Approx(0).margin(1e-3));
    CHECK(white.b == Approx(0).margin(1e-3));
    const Lab red = rgb_to_lab({1, 0, 0});  // Bruce Lindbloom's D65 sRGB figures
    CHECK(red.L == Approx(53.2408).margin(1e-3));
    CHECK(red.a == Approx(80.0925).margin(2e-3));
    CHECK(red.b == Approx(67.2032).margin(2e-3));
}

TEST_CASE("colour conversions round-trip", "[core][colour]") {
    for (double r = 0; r <= 1.0; r += 0.25)
        for (double g = 0; g <= 1.0; g += 0.25)
            for (double b = 0; b <= 1.0; b += 0.25) {
                const Rgb c{r, g, b};
                const Rgb back = lab_to_rgb(lch_to_lab(lab_to_lch(rgb_to_lab(c))));
                CHECK(back.r == Approx(r).margin(1e-6));
                CHECK(back.g == Approx(g).margin(1e-6));
                CHECK(back.b == Approx(b).margin(1e-6));
                const Rgb hsv = hsv_to_rgb(rgb_to_hsv(c));
                CHECK(hsv.r == Approx(r).margin(1e-12));
                CHECK(hsv.g == Approx(g).margin(1e-12));
                CHECK(hsv.b == Approx(b).margin(1e-12));
            }
}

TEST_CASE("HSV of known colours", "[core][colour]") {
    const Hsv h = rgb_to_hsv({0, 0.5, 1});
    CHECK(h.h == Approx(210));
    CHECK(h.s == Approx(1));
    CHECK(h.v == Approx(1));
    CHECK(rgb_to_hsv({1, 0, 1}).h == Approx(300));
}

TEST_CASE("hex colours parse in either case and reject malformed text", "[core][colour]") {
    Rgb a, b;
    REQUIRE(parse_hex("#1e8921", a));
    REQUIRE(parse_hex("1E8921", b));
    CHECK(a.r == b.r);
    CHECK(a.g == b.g);
    CHECK(to_hex(a) == "#1E8921");
    CHECK_FALSE(parse_hex("#1E892", a));
    CHECK_FALSE(parse_hex("#1E89ZZ", a));
    CHECK_FALSE(parse_hex("", a));
}
