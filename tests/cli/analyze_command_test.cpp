// `tessera analyze`, run as a user would.
#include <catch2/catch.hpp>

#include <regex>

#include "core/rng.hpp"
#include "job/manifest.hpp"
#include "sampler/samples_csv.hpp"
#include "sampler/sampler.hpp"
#include "support.hpp"

using namespace tessera;

// The number after "key": at the top level of the JSON text (the first occurrence).
static double json_number(const std::string& json, const std::string& key) {
    std::smatch m;
    const std::regex re("\"" + key + "\": (-?[0-9.eE+-]+)");
    REQUIRE(std::regex_search(json, m, re));
    return std::stod(m[1]);
}

static std::string quote(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

TEST_CASE("analyze reports counts, spacing, overlaps and blue-noise spectrum as one JSON object", "[cli][analyze]") {
    std::vector<sampler::ClassParams> classes(3);
    classes[0].a = classes[0].b = 2, classes[0].ratio = 1;
    classes[1].a = 2, classes[1].b = 1, classes[1].ratio = 2, classes[1].orientation = sampler::Orientation::Random;
    classes[2].a = classes[2].b = 1, classes[2].ratio = 3;
    Rng rng(5);
    const auto samples = sampler::sample(sampler::straight_repeat(150, 100), classes, rng);
    test::TempDir dir;
    const auto csv = dir.path / "tile.samples.csv";
    test::write_file(csv, sampler::format_samples_csv(sampler::with_proxies(samples, classes)));

    const auto r = test::tessera("analyze " + quote(csv) + " --size 150,100 --json --out " + quote(dir.path / "out"));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.err.empty());
    REQUIRE(r.out.size() > 2);
    CHECK(r.out.front() == '{');
    CHECK(r.out.substr(r.out.size() - 2) == "}\n");
    CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 1);
    CHECK(json_number(r.out, "count") == samples.size());
    CHECK(json_number(r.out, "overlapping_pairs") == 0);
    CHECK(json_number(r.out, "low_frequency_ratio") < 0.3);  // white noise: 1
    CHECK(json_number(r.out, "nn_mean_normalized") > 0.7);   // white noise: 0.5
    CHECK(json_number(r.out, "min_spacing_mm") >= 2 - 1e-9);  // two unit circles touch at 2 mm
    CHECK(r.out.find("\"toroidal\": true") != std::string::npos);
    CHECK(r.out.find("\"class\": 2") != std::string::npos);
    const std::string png = test::read_file(dir.path / "out" / "tile.samples.spectrum.png");
    CHECK(png.substr(1, 3) == "PNG");

    const auto text = test::tessera("analyze " + quote(csv) + " --size 150,100");
    CHECK(text.exit_code == 0);
    CHECK(text.out.find("overlapping proxy pairs (> 1e-6 mm): 0") != std::string::npos);
    CHECK(text.out.find("radial power spectrum") != std::string::npos);
}

TEST_CASE("analyze counts overlapping proxies across the tile's edges", "[cli][analyze]") {
    test::TempDir dir;
    const auto csv = dir.path / "s.csv";
    // Circles of radius 1 at x = 0.5 and x = 9.2: 1.3 mm apart across the left/right edge.
    test::write_file(csv, "x_mm,y_mm,class,angle_deg,a_mm,b_mm\n0.5,5,0,0,1,1\n9.2,5,0,0,1,1\n5,1,1,0,1,1\n");
    const auto wrapped = test::tessera("analyze " + quote(csv) + " --size 10,10 --json");
    REQUIRE(wrapped.exit_code == 0);
    CHECK(json_number(wrapped.out, "overlapping_pairs") == 1);
    CHECK(json_number(wrapped.out, "min_spacing_mm") == Approx(1.3));
    // Without --size: the bounding box, no wrap.
    const auto flat = test::tessera("analyze " + quote(csv) + " --json");
    REQUIRE(flat.exit_code == 0);
    CHECK(flat.out.find("\"toroidal\": false") != std::string::npos);
    CHECK(json_number(flat.out, "overlapping_pairs") == 0);
}

TEST_CASE("analyze takes the repeat and tile from the CSV's comment line, and reports rho and coverage",
          "[cli][analyze]") {
    test::TempDir dir;
    const auto csv = dir.path / "s.csv";
    // Radius-1 circles at (1, 10) and (19, 1) in a 20 x 20 mm tile: across the left edge the
    // half-drop copy of the second is at (-1, 11), sqrt(5) mm away; straight, at (-1, 1), sqrt(85).
    const std::string rows = "x_mm,y_mm,class,angle_deg,a_mm,b_mm\n1,10,0,0,1,1\n19,1,1,0,1,1\n";
    test::write_file(csv, "# repeat=half-drop size_mm=20,20\n" + rows);
    const auto r = test::tessera("analyze " + quote(csv) + " --json");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.out.find("\"repeat\": \"half-drop\"") != std::string::npos);
    CHECK(json_number(r.out, "min_spacing_mm") == Approx(std::sqrt(5.0)));
    // rho = d_min / sqrt(2 A / (sqrt(3) N)) with A = 400, N = 2; coverage = 2 pi / 400.
    CHECK(json_number(r.out, "rho") == Approx(std::sqrt(5.0) / std::sqrt(2 * 400 / (std::sqrt(3.0) * 2))));
    CHECK(json_number(r.out, "coverage") == Approx(2 * M_PI / 400));
    // The flags win over the comment.
    const auto straight = test::tessera("analyze " + quote(csv) + " --repeat straight --json");
    REQUIRE(straight.exit_code == 0);
    CHECK(json_number(straight.out, "min_spacing_mm") == Approx(std::sqrt(85.0)));
}

// The "provenance" object of analyze's JSON, read with Python's json module: the last top-level
// key, the software, then each input's name and hash, one a line.
static std::string json_provenance(const test::TempDir& dir, const std::string& json) {
    test::write_file(dir.path / "report.json", json);
    const auto r = test::run("python3 -c 'import json, sys\nd = json.load(open(sys.argv[1]))\np = d[\"provenance\"]\n"
                             "print(list(d)[-1], p[\"software\"], *[i[\"name\"] + \" \" + i[\"hash\"] for i in p[\"inputs\"]], "
                             "sep=\"\\n\")' " + quote(dir.path / "report.json"));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    return r.out;
}

TEST_CASE("analyze's JSON names the sample set: each CSV's name and the manifest's digest of its bytes", "[cli][analyze]") {
    test::TempDir dir;
    const auto csv = dir.path / "sets/a/tile.samples.csv";
    std::filesystem::create_directories(csv.parent_path());
    const std::string bytes = "# repeat=straight size_mm=20,20\nx_mm,y_mm,class,angle_deg,a_mm,b_mm\n1,10,0,0,1,1\n19,1,1,0,1,1\n";
    test::write_file(csv, bytes);
    const std::string hash = job::Digest().add_file(csv).hex();
    REQUIRE(hash.size() == 16);
    const auto r = test::tessera("analyze " + quote(csv) + " --json");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(json_provenance(dir, r.out) == "provenance\nTessera " TESSERA_VERSION "\ntile.samples.csv " + hash + "\n");
    CHECK(test::tessera("analyze " + quote(csv) + " --json").out == r.out);  // deterministic

    // The same bytes elsewhere: the same record (no folders in it); one byte changed: another hash.
    const auto moved = dir.path / "elsewhere/tile.samples.csv";
    std::filesystem::create_directories(moved.parent_path());
    test::write_file(moved, bytes);
    CHECK(json_provenance(dir, test::tessera("analyze " + quote(moved) + " --json").out) ==
          "provenance\nTessera " TESSERA_VERSION "\ntile.samples.csv " + hash + "\n");
    std::string edited = bytes;
    edited[edited.find("19,1") + 1] = '8';  // 18,1: still in the tile
    const auto other = dir.path / "other.csv";
    test::write_file(other, edited);
    const std::string other_hash = job::Digest().add_file(other).hex();
    CHECK(other_hash != hash);
    // Several runs: every input, in order.
    CHECK(json_provenance(dir, test::tessera("analyze " + quote(csv) + " " + quote(other) + " --json").out) ==
          "provenance\nTessera " TESSERA_VERSION "\ntile.samples.csv " + hash + "\nother.csv " + other_hash + "\n");
}

TEST_CASE("analyze rejects bad input with exit code 2 and a positioned message", "[cli][analyze]") {
    test::TempDir dir;
    const auto bad = dir.path / "bad.csv";
    test::write_file(bad, "x_mm,y_mm,class,angle_deg,a_mm,b_mm\n1,2,0,0,1,1\n3,four,0,0,1,1\n");
    auto r = test::tessera("analyze " + quote(bad) + " --json --out " + quote(dir.path / "out"));
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(r.err == bad.string() + ":3:3: y_mm = 'four' is not a finite number\n");
    CHECK_FALSE(std::filesystem::exists(dir.path / "out"));

    const auto header = dir.path / "header.csv";
    test::write_file(header, "x,y\n");
    r = test::tessera("analyze " + quote(header));
    CHECK(r.exit_code == 2);
    CHECK(r.err.rfind(header.string() + ":1:1: expected the header", 0) == 0);

    const auto good = dir.path / "good.csv";
    test::write_file(good, "x_mm,y_mm,class,angle_deg,a_mm,b_mm\n1,2,0,0,1,1\n30,2,0,0,1,1\n");
    r = test::tessera("analyze " + quote(good) + " --size 20,20");
    CHECK(r.exit_code == 2);
    CHECK(r.err.rfind(good.string() + ":3: the sample at (30, 2) lies outside", 0) == 0);
    CHECK(test::tessera("analyze " + quote(good) + " --size 20").exit_code == 2);
    CHECK(test::tessera("analyze " + quote(good) + " --size -1,5").exit_code == 2);
    // Once printed inf, -nan and 442 overlapping pairs.
    r = test::tessera("analyze " + quote(good) + " --size 1e308,1e308 --json --out " + quote(dir.path / "out"));
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find("too large") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir.path / "out"));
    CHECK(test::tessera("analyze " + quote(good) + " --size 40,40 --repeat diagonal").exit_code == 2);
    CHECK(test::tessera("analyze " + quote(good) + " --size 40,40 --repeat drop:1.5").exit_code == 2);
    CHECK(test::tessera("analyze " + quote(good) + " --repeat mirror").exit_code == 2);  // no tile size anywhere
    const auto comment = dir.path / "comment.csv";
    test::write_file(comment, "# repeat=spiral size_mm=40,40\nx_mm,y_mm,class,angle_deg,a_mm,b_mm\n1,2,0,0,1,1\n");
    r = test::tessera("analyze " + quote(comment));
    CHECK(r.exit_code == 2);
    CHECK(r.err.rfind(comment.string() + ":1:1: bad repeat comment", 0) == 0);
    // CSVs whose comment, coordinates or classes are wrong (issue 9's audit): one
    // positioned line, exit 2, nothing on stdout, no --out directory.
    const std::string h = "x_mm,y_mm,class,angle_deg,a_mm,b_mm\n";
    const struct {
        const char* csv;
        const char* position;  // what err starts with after the file name
        const char* word;
    } csvs[] = {
        {"# repeat=straight size_mm=10,10\n", ":4: the sample at (30, 2) lies outside the 10 x 10 mm tile", ""},
        {"# repeat=straight size_mm=1e308,1e308\n", ":1:1: the tile (1e+308 x 1e+308 mm) is too large", "1 km"},
        {"# repeat=half-drop size_mm=0,10\n", ":1:1: bad repeat comment", "positive"},
        {"# repeat=drop size_mm=40,40 drop_fraction=1.5\n", ":1:1: bad repeat comment", "between 0 and 1"},
        {"", ":2:1: x_mm = 'nan' is not a finite number", "nan"},
        {"", ":2:3: y_mm = 'inf' is not a finite number", "inf"},
        {"", ":2:5: class must be a whole number from 0 to 4095", "4095"},
        {"", ":2:9: a_mm must be positive and at most 1000000 mm", "1000000"},
    };
    const char* rows[] = {"1,2,0,0,1,1\n30,2,0,0,1,1\n", "1,2,0,0,1,1\n30,2,0,0,1,1\n", "1,2,0,0,1,1\n",
                          "1,2,0,0,1,1\n", "nan,2,0,0,1,1\n", "1,inf,0,0,1,1\n", "1,2,9999,0,1,1\n",
                          "1,2,0,0,1e308,1\n"};
    for (std::size_t i = 0; i < std::size(csvs); ++i) {
        const auto f = dir.path / ("case" + std::to_string(i) + ".csv");
        test::write_file(f, csvs[i].csv + h + rows[i]);
        r = test::tessera("analyze " + quote(f) + " --json --out " + quote(dir.path / "out"));
        INFO(i << ": " << r.err);
        CHECK(r.exit_code == 2);
        CHECK(r.out.empty());
        CHECK(r.err.rfind(f.string() + csvs[i].position, 0) == 0);
        CHECK(r.err.find(csvs[i].word) != std::string::npos);
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
        CHECK_FALSE(std::filesystem::exists(dir.path / "out"));
    }
    CHECK(test::tessera("analyze " + quote(dir.path / "missing.csv")).exit_code == 2);
    CHECK(test::tessera("analyze").exit_code == 2);
    CHECK(test::tessera("analyze " + quote(good) + " --bogus").exit_code == 2);
    const auto help = test::tessera("analyze --help");
    CHECK(help.exit_code == 0);
    CHECK(help.out.find("--size") != std::string::npos);
}

// Every number after "key": in the JSON text, in order.
static std::vector<double> json_numbers(const std::string& json, const std::string& key) {
    std::vector<double> out;
    const std::regex re("\"" + key + "\": (-?[0-9.eE+-]+)");
    for (auto it = std::sregex_iterator(json.begin(), json.end(), re); it != std::sregex_iterator(); ++it)
        out.push_back(std::stod((*it)[1]));
    return out;
}

TEST_CASE("analyze averages the spectra of several runs, per class, and plots them", "[cli][analyze]") {
    std::vector<sampler::ClassParams> classes(3);
    const sampler::Repeat tile = sampler::make_repeat({"half-brick"}, 70, 60);
    test::TempDir dir;
    std::string files;
    for (int k = 0; k < 3; ++k) {
        Rng rng(30 + k);
        const auto csv = dir.path / ("run" + std::to_string(k) + ".samples.csv");
        test::write_file(csv, sampler::format_samples_csv(sampler::with_proxies(sampler::sample(tile, classes, rng), classes), &tile));
        files += " " + quote(csv);
    }
    const auto out = dir.path / "plots";
    const auto r = test::tessera("analyze" + files + " --json --out " + quote(out));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 1);
    CHECK(r.out.find("\"repeat\": \"half-brick\"") != std::string::npos);
    CHECK(json_numbers(r.out, "overlapping_pairs") == std::vector<double>(3, 0.0));  // one per run
    // The union and each class over all three runs, each with little power below its
    // principal frequency (white noise: 1).
    const auto runs = json_numbers(r.out, "runs");
    CHECK(runs == std::vector<double>(4, 3.0));
    for (const double w : json_numbers(r.out, "white_noise_anisotropy_db")) CHECK(w == Approx(-10 * std::log10(3.0)));
    const auto below = json_numbers(r.out, "power_below_principal");
    REQUIRE(below.size() == 4);
    for (const double b : below) CHECK(b < 0.6);
    for (const std::string name : {"run0.samples", "run0.samples.class0", "run0.samples.class1", "run0.samples.class2"})
        for (const std::string kind : {".spectrum.png", ".radial.png"}) {
            INFO(name + kind);
            CHECK(test::read_file(out / (name + kind)).substr(1, 3) == "PNG");
            CHECK(r.out.find((out / (name + kind)).string()) != std::string::npos);
        }
    const auto text = test::tessera("analyze" + files);
    CHECK(text.exit_code == 0);
    CHECK(text.out.find("spectra, mean of 3 runs") != std::string::npos);

    // Runs of another tile cannot be averaged in: a positioned error, nothing written.
    const auto other = dir.path / "other.samples.csv";
    Rng rng(9);
    const sampler::Repeat wider = sampler::make_repeat({"half-brick"}, 80, 60);
    test::write_file(other, sampler::format_samples_csv(sampler::with_proxies(sampler::sample(wider, classes, rng), classes), &wider));
    const auto bad = test::tessera("analyze" + files + " " + quote(other) + " --json --out " + quote(dir.path / "none"));
    CHECK(bad.exit_code == 2);
    CHECK(bad.out.empty());
    CHECK(bad.err.rfind(other.string() + ":1:1: the tile 'repeat=half-brick size_mm=80,60", 0) == 0);
    CHECK(std::count(bad.err.begin(), bad.err.end(), '\n') == 1);
    CHECK_FALSE(std::filesystem::exists(dir.path / "none"));
}

TEST_CASE("analyze --warp undoes the anisotropy of a set of aligned ellipses", "[cli][analyze]") {
    // Ellipses twice as long in x, all along x: spaced twice as far in x as in y.
    std::vector<sampler::ClassParams> classes(2);
    for (auto& c : classes) c.a = 1.6, c.b = 0.8;
    const sampler::Repeat tile = sampler::straight_repeat(80, 60);
    Rng rng(4);
    test::TempDir dir;
    const auto csv = dir.path / "aniso.samples.csv";
    test::write_file(csv, sampler::format_samples_csv(sampler::with_proxies(sampler::sample(tile, classes, rng), classes), &tile));
    const auto plain = test::tessera("analyze " + quote(csv) + " --json");
    const auto warped = test::tessera("analyze " + quote(csv) + " --warp auto --json");
    INFO(warped.err);
    REQUIRE(plain.exit_code == 0);
    REQUIRE(warped.exit_code == 0);
    std::smatch m;
    REQUIRE(std::regex_search(warped.out, m, std::regex("\"warp\": \\[([0-9.]+), ([0-9.]+)\\]")));
    CHECK(std::stod(m[1]) == Approx(1 / std::sqrt(2.0)));
    CHECK(std::stod(m[2]) == Approx(std::sqrt(2.0)));
    // Warped back, the nearest neighbours are as far in every direction: rho rises.
    CHECK(json_number(warped.out, "rho") > json_number(plain.out, "rho") + 0.1);
    CHECK(json_number(warped.out, "overlapping_pairs") == 0);
    CHECK(json_number(warped.out, "coverage") == Approx(json_number(plain.out, "coverage")));
    const auto given = test::tessera("analyze " + quote(csv) + " --warp 0.5,1 --json");
    REQUIRE(given.exit_code == 0);
    CHECK(given.out.find("\"tile_mm\": [40, 60]") != std::string::npos);

    for (const std::string w : {"0,1", "2", "big", "1e300,1"}) {
        INFO(w);
        const auto r = test::tessera("analyze " + quote(csv) + " --warp " + w);
        CHECK(r.exit_code == 2);
        CHECK(r.err.find("--warp") != std::string::npos);
    }
    const auto leaning = dir.path / "leaning.csv";
    test::write_file(leaning, "x_mm,y_mm,class,angle_deg,a_mm,b_mm\n1,2,0,45,2,1\n5,5,0,45,2,1\n");
    const auto r = test::tessera("analyze " + quote(leaning) + " --size 10,10 --warp auto");
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("45 degrees") != std::string::npos);
}

TEST_CASE("analyze's spectra of a 100 k set reach past its principal frequency", "[cli][analyze]") {
    std::vector<sampler::ClassParams> classes(1);
    classes[0].a = classes[0].b = 1;
    const sampler::Repeat tile = sampler::straight_repeat(740, 740);  // about 100,000 unit circles
    Rng rng(3);
    const auto samples = sampler::sample(tile, classes, rng);
    REQUIRE(samples.size() > 90000);
    test::TempDir dir;
    const auto csv = dir.path / "big.samples.csv";
    test::write_file(csv, sampler::format_samples_csv(sampler::with_proxies(samples, classes), &tile));
    const auto r = test::tessera("analyze " + quote(csv) + " --json");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    // Rings in units of the principal frequency: with ±128 cycles they stopped at 0.4 of it.
    std::smatch rings;
    REQUIRE(std::regex_search(r.out, rings, std::regex("\"frequency\": \\[[^\\]]*, ([0-9.]+)\\]")));
    CHECK(std::stod(rings[1]) > 1.5);  // the last ring
    for (const double b : json_numbers(r.out, "power_below_principal")) CHECK(b < 0.6);
    CHECK(json_number(r.out, "low_frequency_ratio") < 0.3);
}
