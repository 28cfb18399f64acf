// Validates the size-independent features against the 2011 model's own feature vector for
// one palette (../shared/datasets/palettes/odonovan-2011/testFeatures.txt).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "palette/features.hpp"
#include "palette/gradation.hpp"
#include "palette/harmony.hpp"
#include "support.hpp"

using namespace tessera;
using namespace tessera::palette;

namespace {

const std::filesystem::path k2011 = test::shared_dir() / "datasets/palettes/odonovan-2011";

std::vector<std::vector<double>> read_table(const std::filesystem::path& p) {
    std::ifstream f(p);
    REQUIRE(f);
    std::vector<std::vector<double>> rows;
    std::string line;
    while (std::getline(f, line)) {
        std::vector<double> row;
        std::stringstream s(line);
        std::string cell;
        while (std::getline(s, cell, ',')) row.push_back(std::stod(cell));
        if (!row.empty()) rows.push_back(row);
    }
    return rows;
}

std::vector<float> flatten(const std::vector<std::vector<double>>& t) {
    std::vector<float> v;
    for (const auto& r : t) v.insert(v.end(), r.begin(), r.end());
    return v;
}

// The 2011 tables, plugged in only to reproduce the 2011 vector; models estimate their own.
HueStatistics tables_2011() {
    HueStatistics h;
    h.prob = flatten(read_table(k2011 / "hueProb.txt"));
    h.joint = flatten(read_table(k2011 / "hueJoint.txt"));
    h.adj = flatten(read_table(k2011 / "hueAdj.txt"));
    REQUIRE(h.prob.size() == kHueBins);
    REQUIRE(h.joint.size() == kHueBins * kHueBins);
    REQUIRE(h.adj.size() == kHueBins * kHueBins);
    return h;
}

// The 2011 remap of HSV hue to its colour wheel: a piecewise cubic whose breaks are the
// second line of hueRemap.txt and whose pieces (a, b, c, d) follow, y = a t^3 + b t^2 + c t + d.
double remap_2011(double hue01) {
    const auto t = read_table(k2011 / "hueRemap.txt");
    const auto& breaks = t[1];
    size_t k = 0;
    while (k + 2 < breaks.size() && breaks[k + 1] <= hue01) ++k;
    const auto& c = t[2 + k];
    const double x = hue01 - breaks[k];
    return ((c[0] * x + c[1]) * x + c[2]) * x + c[3];
}

std::map<std::string, double> features_2011() {
    std::ifstream names(k2011 / "featureNames.txt"), values(k2011 / "testFeatures.txt");
    REQUIRE(names);
    REQUIRE(values);
    std::map<std::string, double> m;
    std::string name;
    double v;
    while (names >> name && values >> v) m[name] = v;
    return m;
}

// 5 significant digits in the file; the port's colour matrices differ from ours in the 5th.
bool close(double a, double b) { return std::fabs(a - b) <= 1e-4 * std::fabs(b) + std::min(2e-5, 1e-3 * std::fabs(b)) + 1e-12;
}

}  // namespace

TEST_CASE("every feature shared with the 2011 model reproduces its test vector", "[palette][features]") {
    const auto expected = features_2011();
    REQUIRE(expected.size() >= 333);
    // The 2011 test vector was computed from the colours rounded to 4 decimals (its rgb-*
    // features read 0.1176, not 0.117647).
    Palette p = parse_palette("#1E8921 #1646AE #EACA08 #B01C08 #1646AE");
    for (int i = 0; i < p.size; ++i) {
        auto r4 = [](double v) { return std::round(v * 1e4) / 1e4; };
        p.colours[i] = {r4(p[i].r), r4(p[i].g), r4(p[i].b)};
    }
    PaletteCoords c = palette_coords(p);
    // The 2011 conventions that this implementation deliberately does not share (see
    // features.hpp): CIELAB of un-decoded sRGB, CHSV on the remapped hue.
    for (int i = 0; i < c.n; ++i) {
        const Lab l = xyz_to_lab(linear_rgb_to_xyz(p[i]));
        c.lab[i] = {l.L / 100, l.a / 128, l.b / 128};
        const double r = remap_2011(c.hsv[i][0]) * 2 * 3.14159265358979323846;
        c.chsv[i] = {c.hsv[i][1] * std::cos(r), -c.hsv[i][1] * std::sin(r), c.hsv[i][2]};
    }
    FeatureVector f;
    extract_features(c, tables_2011(), f.data());
    const auto& names = feature_names();
    int compared = 0;
    for (int i = 0; i < kThesisFeatureCount; ++i) {
        const auto it = expected.find(names[i]);
        if (it == expected.end() || names[i] == "hsvEntropy") continue;
        INFO(names[i] << ": ours " << f[i] << ", 2011 " << it->second);
        if (names[i].find("PlaneNormal") != std::string::npos) {
            // The 2011 normal has its SVD's arbitrary sign: compare the axis.
            const std::string base = names[i].substr(0, names[i].size() - 1);
            const int d = names[i].back() - '1';
            double dot = 0;
            for (int k = 0; k < 3; ++k) dot += f[i - d + k] * expected.at(base + std::to_string(k + 1));
            CHECK(close(std::fabs(f[i]), std::fabs(it->second)));
            CHECK(std::fabs(std::fabs(dot) - 1) < 1e-3);
        } else {
            CHECK(close(f[i], it->second));
        }
        ++compared;
    }
    CHECK(compared == 72 + 21 + 24);
}

TEST_CASE("hue entropy: the 2011 value is that of five kernels at 0 degrees; spread hues raise it",
          "[palette][features]") {
    const int at_zero[5] = {0, 0, 0, 0, 0};
    CHECK(std::fabs(hue_entropy(at_zero, 5) - features_2011().at("hsvEntropy")) < 1e-4);
    const int spread[5] = {0, 72, 144, 216, 288}, rotated[5] = {100, 172, 244, 316, 28};
    CHECK(hue_entropy(spread, 5) > hue_entropy(at_zero, 5) + 0.5);
    CHECK(hue_entropy(rotated, 5) == Approx(hue_entropy(spread, 5)));  // rotation invariant
    CHECK(hue_entropy(nullptr, 0) == Approx(5.9));
}

TEST_CASE("features do not depend on the palette's size or case and are finite", "[palette][features]") {
    HueStatistics hue = estimate_hue_statistics({parse_palette("#FF0000 #00FF00 #0000FF"), parse_palette("#123456 #ABCDEF")});
    const char* colours[] = {"#1E8921", "#1646AE", "#EACA08", "#B01C08", "#1646AE", "#FFFFFF",
                             "#000000", "#808080", "#7F00FF", "#00FFC8", "#FF7700", "#334455"};
    std::string text;
    for (int n = 1; n <= kMaxPaletteSize; ++n) {
        text += std::string(n > 1 ? " " : "") + colours[n - 1];
        FeatureVector f;
        palette_features(parse_palette(text), hue, f.data());
        for (int i = 0; i < kFeatureCount; ++i) {
            INFO(n << " colours, " << feature_names()[i]);
            CHECK(std::isfinite(f[i]));
        }
    }
    FeatureVector a, b;
    palette_features(parse_palette("#abcdef #0a0b0c"), hue, a.data());
    palette_features(parse_palette("#ABCDEF #0A0B0C"), hue, b.data());
    CHECK(a == b);
}

TEST_CASE("gradation R^2 is 1 on a line, low on a zigzag, and hue unwraps through 0", "[palette][features]") {
    const double line[4] = {10, 20, 30, 40}, zigzag[4] = {10, 40, 10, 40};
    CHECK(gradation_r2(line, 4) == Approx(1));
    CHECK(gradation_r2(zigzag, 4) < 0.3);
    const double hues[4] = {340, 350, 0, 10};
    CHECK(hue_gradation_r2(hues, 4) == Approx(1));
}

TEST_CASE("Ou-Luo harmony: identical colours beat a clashing pair; symmetric", "[palette][features]") {
    const Lab grey{50, 0, 0}, red{50, 70, 50}, green{60, -70, 60};
    CHECK(ou_luo_harmony(grey, grey) > ou_luo_harmony(red, green));
    CHECK(ou_luo_harmony(red, green) == Approx(ou_luo_harmony(green, red)));
    // Chroma-free pair: E_C ~ 0.0009 so the hue term nearly vanishes; CH = H_C + H_L.
    const double hl = 0.28 + 0.54 * std::tanh(-3.88 + 0.029 * 100) + 0.14 + 0.15 * std::tanh(-2.0);
    CHECK(ou_luo_harmony(grey, grey) == Approx(0.04 + 0.53 * std::tanh(0.8) + hl).margin(0.01));
}

TEST_CASE("Ou-Luo hue term: the trigonometry-free form equals the textbook one", "[palette][features]") {
    for (const Lab lab : {Lab{50, 70, 50}, Lab{80, -20, 90}, Lab{30, 10, -60}, Lab{60, -50, -5}, Lab{40, 0.5, 0.2}}) {
        const Lch l = lab_to_lch(lab);
        CHECK(ou_luo_hue_term(lab, l.C, l.h) == Approx(ou_luo_hue_term(l.L, l.C, l.h)).margin(1e-12));
    }
}

TEST_CASE("hue features of palettes without visible hues: no spread, floor logs", "[palette][features]") {
    const HueStatistics hue = estimate_hue_statistics({parse_palette("#FF0000 #00FF00 #0000FF")});
    FeatureVector f;
    palette_features(parse_palette("#FFFFFF #808080 #101010"), hue, f.data());  // greys only
    const auto& names = feature_names();
    for (int i = 0; i < kFeatureCount; ++i) {
        if (names[i].rfind("hsvHue", 0) != 0) continue;
        INFO(names[i]);
        if (names[i].find("StdDev") != std::string::npos) CHECK(f[i] == 0);
        else if (names[i].find("Log") != std::string::npos) CHECK(f[i] == Approx(std::log(1e-6)));
        else CHECK(f[i] == 0);
    }
    palette_features(parse_palette("#FF0000 #808080"), hue, f.data());  // one visible: no adjacent pair
    for (int i = 0; i < kFeatureCount; ++i)
        if (names[i] == "hsvHueAdjProbLogStdDev" || names[i] == "hsvHueJointProbStdDev") CHECK(f[i] == 0);
}
