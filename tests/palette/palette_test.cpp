#include <catch2/catch.hpp>

#include <cmath>

#include "palette/palette.hpp"
#include "palette/palette_csv.hpp"
#include "support.hpp"

using namespace tessera;
using namespace tessera::palette;

TEST_CASE("parse_palette reads 1 to 12 colours in either case and rejects bad input", "[palette]") {
    const Palette p = parse_palette("#1e8921, 1646AE  #EACA08");
    REQUIRE(p.size == 3);
    CHECK(palette_to_hex_list(p) == "#1E8921 #1646AE #EACA08");
    CHECK_THROWS_AS(parse_palette(""), Error);
    CHECK_THROWS_AS(parse_palette("  , "), Error);
    CHECK_THROWS_AS(parse_palette("#12345G"), Error);
    CHECK_THROWS_AS(parse_palette("#1234567"), Error);
    std::string twelve, thirteen;
    for (int i = 0; i < 12; ++i) twelve += "#102030 ";
    CHECK(parse_palette(twelve).size == 12);
    thirteen = twelve + "#FFFFFF";
    CHECK_THROWS_AS(parse_palette(thirteen), Error);
}

TEST_CASE("read_palette_csv: quoted names, short rows, positioned errors", "[palette]") {
    test::TempDir dir;
    const auto good = dir.path / "good.csv";
    test::write_file(good, "id,name,c1,c2,c3,rating\n1,\"\"\"Kind, of\"\" Blue\",#6C9DAD,#a09fad,#353E44,2.5\n2,x,#000000,,,4\n");
    const auto rows = read_palette_csv(good, true);
    REQUIRE(rows.size() == 2);
    CHECK(rows[0].palette.size == 3);
    CHECK(rows[0].rating == 2.5);
    CHECK(rows[1].palette.size == 1);
    CHECK(rows[1].line == 3);
    CHECK(std::isnan(rows[0].user_normalized));  // no such column

    const auto normalized = dir.path / "normalized.csv";
    test::write_file(normalized, "c1,rating,user_normalized\n#000000,3,-0.25\n#FFFFFF,4,x\n");
    try {
        read_palette_csv(normalized, true);
        FAIL("expected an error");
    } catch (const Error& e) {
        CHECK(e.pos().line == 3);
        CHECK(e.pos().column == 11);
        CHECK(e.formatted().find("user_normalized") != std::string::npos);
    }
    test::write_file(normalized, "c1,rating,user_normalized\n#000000,3,-0.25\n");
    CHECK(read_palette_csv(normalized, true)[0].user_normalized == -0.25);

    const auto no_rating = dir.path / "no_rating.csv";
    test::write_file(no_rating, "c1,c2\n#000000,#FFFFFF\n");
    CHECK(read_palette_csv(no_rating, false).size() == 1);
    try {
        read_palette_csv(no_rating, true);
        FAIL("expected an error");
    } catch (const Error& e) {
        CHECK(e.pos().line == 1);
        CHECK(e.formatted().find("rating") != std::string::npos);
    }
    std::string wide = "c1,c2,c3,c4,c5,c6,c7,c8,c9,c10,c11,c12,c13\n";
    const auto too_wide = dir.path / "wide.csv";
    test::write_file(too_wide, wide);
    CHECK_THROWS_AS(read_palette_csv(too_wide, false), Error);
    const auto bad = dir.path / "bad.csv";
    test::write_file(bad, "c1,c2,rating\n#000000,#FFFFFF,3\n#000000,#GGGGGG,3\n");
    try {
        read_palette_csv(bad, true);
        FAIL("expected an error");
    } catch (const Error& e) {
        CHECK(e.pos().file == bad.string());
        CHECK(e.pos().line == 3);
        CHECK(e.pos().column == 9);
    }
}
