// The `tessera palette` commands as a user runs them, with the shipped models/default.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <regex>

#include "support.hpp"

namespace {

const std::string kMturk = (test::shared_dir() / "datasets/palettes/mturk-train.csv").string();

double json_number(const std::string& json, const std::string& key) {
    const std::regex re("\"" + key + "\": ([-0-9.eE+]+)");
    std::smatch m;
    REQUIRE(std::regex_search(json, m, re));
    return std::stod(m[1]);
}

// The header and the first `rows` palettes of the MTurk training split, written to `file`.
std::filesystem::path mturk_head(const std::filesystem::path& file, int rows) {
    const std::string all = test::read_file(kMturk);
    size_t cut = 0;
    for (int lines = 0; lines <= rows; ++lines) cut = all.find('\n', cut) + 1;
    test::write_file(file, all.substr(0, cut));
    return file;
}

}  // namespace

TEST_CASE("palette rate: 1 to 12 colours give finite ratings on the 1-5 scale; case does not matter",
          "[palette][cli]") {
    const char* colours[] = {"#1e8921", "#1646ae", "#eaca08", "#b01c08", "#ffffff", "#000000",
                             "#808080", "#7f00ff", "#00ffc8", "#ff7700", "#334455", "#fafad2"};
    std::string lower;
    for (int n = 1; n <= 12; ++n) {
        lower += std::string(n > 1 ? " " : "") + colours[n - 1];
        std::string upper = lower;
        for (char& c : upper) c = static_cast<char>(std::toupper(c));
        const auto a = test::tessera("palette rate --json --palette \"" + lower + "\"");
        const auto b = test::tessera("palette rate --json --palette \"" + upper + "\"");
        INFO(a.err);
        REQUIRE(a.exit_code == 0);
        REQUIRE(b.exit_code == 0);
        const double r = json_number(a.out, "rating");
        CHECK(std::isfinite(r));
        CHECK(r >= 1);
        CHECK(r <= 5);
        CHECK(a.out == b.out);
        CHECK(a.out.find("\"colors\": [\"#1E8921\"") != std::string::npos);
    }
}

TEST_CASE("palette rate: bad input exits 2 with a clear message", "[palette][cli]") {
    CHECK(test::tessera("palette rate --palette \"#12345G\"").exit_code == 2);
    CHECK(test::tessera("palette rate --palette \"\"").exit_code == 2);
    CHECK(test::tessera("palette rate --palette \" , \"").exit_code == 2);
    CHECK(test::tessera("palette rate --palette \" \"").err.rfind("--palette:1:1: empty palette", 0) == 0);
    const auto no_hash = test::tessera("palette rate --palette 1E8921");  // a number, not a colour
    CHECK(no_hash.exit_code == 2);
    CHECK(no_hash.err.rfind("--palette:1:1: malformed colour '1E8921'", 0) == 0);
    CHECK(no_hash.out.empty());
    std::string thirteen;
    for (int i = 0; i < 13; ++i) thirteen += "#102030 ";
    const auto r = test::tessera("palette rate --palette \"" + thirteen + "\"");
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("12") != std::string::npos);
    CHECK(test::tessera("palette rate").exit_code == 2);
    CHECK(test::tessera("palette suggest --palette \"#000000\"").exit_code == 2);
    CHECK(test::tessera("palette frobnicate").exit_code == 2);

    test::TempDir dir;
    const auto csv = dir.path / "no_c1.csv";
    test::write_file(csv, "id,rating\n1,3\n");
    const auto e = test::tessera("palette eval --json --data '" + csv.string() + "'");
    CHECK(e.exit_code == 2);
    CHECK(e.err.find(csv.string() + ":1:") != std::string::npos);
    CHECK(e.out.empty());
    const auto bad_row = dir.path / "bad_row.csv";
    test::write_file(bad_row, "c1,c2,rating\n#000000,#FFFFFF,3\n#000000,oops,3\n");
    const auto br = test::tessera("palette rate --csv '" + bad_row.string() + "'");
    CHECK(br.exit_code == 2);
    CHECK(br.err.find(bad_row.string() + ":3:9:") != std::string::npos);

    const auto model = dir.path / "old.model";
    test::write_file(model, "tessera-palette-model 0\n");
    const auto m = test::tessera("palette rate --palette \"#000000\" --model '" + model.string() + "'");
    CHECK(m.exit_code == 2);
    CHECK(m.err.find("version") != std::string::npos);
}

TEST_CASE("palette rate --csv rates every row; --json is one object", "[palette][cli]") {
    test::TempDir dir;
    const auto csv = dir.path / "in.csv";
    test::write_file(csv, "name,c1,c2,c3\na,#1E8921,#1646AE,#EACA08\nb,#ffffff,,\n");
    const auto r = test::tessera("palette rate --csv '" + csv.string() + "' --json");
    REQUIRE(r.exit_code == 0);
    CHECK(r.out.front() == '{');
    CHECK(json_number(r.out, "n") == 2);
    const auto one = test::tessera("palette rate --json --palette \"#1E8921 #1646AE #EACA08\"");
    CHECK(r.out.find("\"rating\": " + std::to_string(json_number(one.out, "rating")).substr(0, 4)) != std::string::npos);
    const auto out = dir.path / "ratings.csv";
    REQUIRE(test::tessera("palette rate --csv '" + csv.string() + "' --out '" + out.string() + "'").exit_code == 0);
    CHECK(test::read_file(out).rfind("line,colors,rating\n2,#1E8921 #1646AE #EACA08,", 0) == 0);
    // With --json too, the file is still the CSV and the JSON object goes to stdout (the --json contract).
    const auto both = test::tessera("palette rate --csv '" + csv.string() + "' --out '" + out.string() + "' --json");
    REQUIRE(both.exit_code == 0);
    CHECK(both.out == r.out);
    CHECK(test::read_file(out).rfind("line,colors,rating\n2,#1E8921 #1646AE #EACA08,", 0) == 0);

    // Rows are rated in blocks on threads; the output does not depend on how many.
    const auto big = mturk_head(dir.path / "big.csv", 5000);
    const auto single = test::tessera("palette rate --csv '" + big.string() + "' --jobs 1");
    const auto two = test::tessera("palette rate --csv '" + big.string() + "' --jobs 2");
    REQUIRE(single.exit_code == 0);
    CHECK(std::count(single.out.begin(), single.out.end(), '\n') == 5001);
    CHECK(single.out == two.out);
    CHECK(test::tessera("palette rate --csv '" + csv.string() + "' --out '" + (dir.path / "no" / "r.csv").string() + "'").exit_code == 2);
}

TEST_CASE("palette eval with the default model on a slice of the MTurk training split", "[palette][cli]") {
    test::TempDir dir;
    const auto csv = mturk_head(dir.path / "slice.csv", 500);
    const auto r = test::tessera("palette eval --json --data '" + csv.string() + "'");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(json_number(r.out, "n") == 500);
    // Rows the model was trained on: it must beat its own constant baseline by far.
    CHECK(json_number(r.out, "r") > 0.7);
    CHECK(json_number(r.out, "mse") < 0.6 * json_number(r.out, "baseline_mse"));
    CHECK(json_number(r.out, "mae") < json_number(r.out, "baseline_mae"));
}

TEST_CASE("palette train: a tiny run writes a model that rate and eval read", "[palette][cli]") {
    test::TempDir dir;
    const auto csv = mturk_head(dir.path / "small.csv", 150);
    const auto model = dir.path / "m";
    const auto t = test::tessera("palette train --data '" + csv.string() + "' --out '" + model.string() +
                                 "' --folds 3 --nets 1 --hidden 4 --epochs 2 --json");
    INFO(t.err);
    REQUIRE(t.exit_code == 0);
    CHECK(t.out.front() == '{');
    CHECK(std::isfinite(json_number(t.out, "cv_r")));
    CHECK(json_number(t.out, "n") == 150);
    const auto r = test::tessera("palette rate --json --model '" + model.string() + "' --palette \"#102030 #A0B0C0\"");
    REQUIRE(r.exit_code == 0);
    CHECK(json_number(r.out, "rating") >= 1);
    const auto e = test::tessera("palette eval --json --model '" + model.string() + "' --data '" + csv.string() + "'");
    REQUIRE(e.exit_code == 0);
    CHECK(json_number(e.out, "n") == 150);

    const auto unrated = dir.path / "unrated.csv";
    test::write_file(unrated, "c1,c2\n#000000,#FFFFFF\n");
    const auto bad = test::tessera("palette train --data '" + unrated.string() + "' --out '" + model.string() + "'");
    CHECK(bad.exit_code == 2);
    CHECK(bad.err.find(unrated.string() + ":1:") != std::string::npos);
    CHECK(test::tessera("palette train --data '" + csv.string() + "' --out '" + model.string() + "' --nets 9 --hidden 64")
              .exit_code == 2);
}

TEST_CASE("palette: --help lists the verbs of the table; an unknown verb is a usage error", "[palette][cli]") {
    const auto h = test::tessera("palette --help");
    REQUIRE(h.exit_code == 0);
    for (const char* verb : {"rate", "eval", "train"}) CHECK(h.out.find(std::string("\n  ") + verb + " ") != std::string::npos);
    const auto u = test::tessera("palette frobnicate");
    CHECK(u.exit_code == 2);
    CHECK(u.err.find("unknown verb 'frobnicate'") != std::string::npos);
    CHECK(test::tessera("palette").exit_code == 2);
}
