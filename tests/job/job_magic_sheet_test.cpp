// [[magic_sheet]] end to end through `tessera run`: the PDFs rasterised by Ghostscript give
// back the previews bit for bit, AND-ing the rasterised sheets gives the stack previews, the
// report carries the figures, re-runs are byte-identical, and bad input fails cleanly.
#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <regex>

#include "evcs/magic_sheet.hpp"
#include "evcs/quality.hpp"
#include "job/image_input.hpp"
#include "print/output_profile.hpp"
#include "print/share_pdf.hpp"
#include "support.hpp"

namespace fs = std::filesystem;

namespace {

// A small page keeps rasterising quick; the job finds it in <job dir>/output_profiles/.
const char* kTinyProfile =
    "name = \"tiny\"\nmedia = \"transparency\"\npage_size_pt = [144, 126]\ndpi = 600\nmargin_pt = 36\n";

void write_png(const fs::path& p, const cv::Mat& m) { REQUIRE(cv::imwrite(p.string(), m)); }

// Small authored images: gradients and shapes for covers, letters for secrets.
void write_images(const fs::path& dir, cv::Size size) {
    cv::Mat a(size, CV_8UC3), b(size, CV_8UC3), c(size, CV_8UC3);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) {
            a.at<cv::Vec3b>(y, x) = {uchar(255 * x / size.width), 120, uchar(255 * y / size.height)};
            b.at<cv::Vec3b>(y, x) = {200, uchar(255 * (x + y) / (size.width + size.height)), 60};
            c.at<cv::Vec3b>(y, x) = {uchar(128 + 100 * std::sin(x * 0.4)), uchar(128 + 100 * std::cos(y * 0.3)), 128};
        }
    cv::circle(a, {size.width / 3, size.height / 2}, size.height / 4, {30, 30, 220}, cv::FILLED);
    cv::rectangle(b, {size.width / 2, 2}, {size.width - 3, size.height / 2}, {20, 160, 20}, cv::FILLED);
    write_png(dir / "common.png", a);
    write_png(dir / "cover1.png", b);
    write_png(dir / "cover2.png", c);
    for (int i = 1; i <= 2; ++i) {
        cv::Mat s(size, CV_8UC3, cv::Scalar(255, 255, 255));
        cv::putText(s, i == 1 ? "A" : "B", {size.width / 4, size.height * 4 / 5}, cv::FONT_HERSHEY_SIMPLEX,
                    size.height / 26.0, {0, 0, 0}, 3);
        write_png(dir / ("secret" + std::to_string(i) + ".png"), s);
    }
}

// k: dots_per_subpixel, after the extra lines ("" leaves it to alignment_mm).
std::string job_text(const std::string& extra = "", const std::string& mode = "color", const std::string& k = "1") {
    return "version = 1\noutput_dir = \"out\"\nseed = 4\n\n[[magic_sheet]]\nname = \"ms\"\ncommon = \"common.png\"\n"
           "shares = [\"cover1.png\", \"cover2.png\"]\nsecrets = [\"secret1.png\", \"secret2.png\"]\nmode = \"" +
           mode + "\"\noptimize = true\nprofile = \"tiny\"\ncopies = 2\n" + extra +
           (k.empty() ? "" : "dots_per_subpixel = " + k + "\n");
}

fs::path setup(const test::TempDir& dir, cv::Size size = {33, 26}) {
    fs::create_directories(dir.path / "output_profiles");
    test::write_file(dir.path / "output_profiles/tiny.toml", kTinyProfile);
    write_images(dir.path, size);
    return dir.path / "job.toml";
}

// Ink (true) per separation of one rasterised page, inside the image.
std::vector<cv::Mat1b> raster_ink(const fs::path& pdf, const fs::path& dir, int page, const cv::Rect& image) {
    fs::create_directories(dir);
    const auto r = test::run("gs -q -dNOPAUSE -dBATCH -dSAFER -sDEVICE=tiffsep -r600 -sOutputFile='" +
                             (dir / "p%d.tif").string() + "' '" + pdf.string() + "'");
    REQUIRE(r.exit_code == 0);
    std::vector<cv::Mat1b> ink;
    for (const char* sep : {"Cyan", "Magenta", "Yellow", "Black"}) {
        const cv::Mat m =
            cv::imread((dir / ("p" + std::to_string(page) + "(" + sep + ").tif")).string(), cv::IMREAD_GRAYSCALE);
        REQUIRE(!m.empty());
        ink.push_back(m(image) < 128);
    }
    return ink;
}

// Ink per C, M, Y from a colour preview (BGR; no cyan ink leaves red, and so on).
std::vector<cv::Mat1b> preview_ink(const fs::path& png) {
    const cv::Mat m = cv::imread(png.string(), cv::IMREAD_COLOR);
    REQUIRE(!m.empty());
    std::vector<cv::Mat> bgr;
    cv::split(m, bgr);
    return {bgr[2] < 128, bgr[1] < 128, bgr[0] < 128};
}

}  // namespace

TEST_CASE("a colour magic sheet prints exactly what its previews show, and its stacks reveal the secrets",
          "[job][magic_sheet]") {
    test::TempDir dir;
    const fs::path job = setup(dir);
    test::write_file(job, job_text());
    const auto r = test::tessera("run '" + job.string() + "' --quiet");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const fs::path out = dir.path / "out";
    for (const char* f : {"ms-common.pdf", "ms-share1.pdf", "ms-share2.pdf", "ms-common.png", "ms-share1.png",
                          "ms-share2.png", "ms-stack1.png", "ms-stack2.png", "ms.report.json"})
        CHECK(fs::exists(out / f));

    const auto profile = tessera::print::read_output_profile(dir.path / "output_profiles/tiny.toml");
    const auto layout = tessera::print::share_layout(profile, {33, 26}, 1, {});
    const cv::Rect image(layout.image_left_px, layout.image_top_px, layout.image_width_px, layout.image_height_px);
    const auto common = raster_ink(out / "ms-common.pdf", dir.path / "r0", 2, image);
    const auto share1 = raster_ink(out / "ms-share1.pdf", dir.path / "r1", 1, image);
    const auto common_preview = preview_ink(out / "ms-common.png"), share1_preview = preview_ink(out / "ms-share1.png");
    const auto stack_preview = preview_ink(out / "ms-stack1.png");
    for (int c = 0; c < 3; ++c) {
        INFO("plane " << c);
        CHECK(cv::countNonZero(common[c] != common_preview[c]) == 0);
        CHECK(cv::countNonZero(share1[c] != share1_preview[c]) == 0);
        // Light passes where neither sheet has ink: the stack is the union of the inks.
        CHECK(cv::countNonZero((common[c] | share1[c]) != stack_preview[c]) == 0);
        // Every 2x2 block of the printed stack lets light through 1 subpixel (secret white) or none.
        const cv::Mat1b clear = ~(common[c] | share1[c]);
        int bad = 0;
        for (int y = 0; y < clear.rows; y += 2)
            for (int x = 0; x < clear.cols; x += 2)
                bad += (clear(y, x) != 0) + (clear(y, x + 1) != 0) + (clear(y + 1, x) != 0) + (clear(y + 1, x + 1) != 0) > 1;
        CHECK(bad == 0);
    }
    CHECK(cv::countNonZero(common[3]) == 0);  // colour sheets leave K empty

    const std::string report = test::read_file(out / "ms.report.json");
    for (const char* key : {"\"without_optimization\"", "\"with_optimization\"", "\"mssim\"", "\"psnr_db\"",
                            "\"leakage_bits_per_block\"", "\"secret_correlation\""})
        CHECK(report.find(key) != std::string::npos);
    const std::regex mssim(
        "\"without_optimization\": \\{\"mssim\": ([0-9.]+).*?\"with_optimization\": \\{\"mssim\": ([0-9.]+)");
    std::smatch m;
    REQUIRE(std::regex_search(report, m, mssim));
    CHECK(std::stod(m[2]) > std::stod(m[1]));
}

// The tolerance measured on the rasterised PDFs, independently of the report: the share's ink
// moved by whole dots (clear film around it), light where neither sheet has ink, correlated
// dot by dot with the secret image scaled to the raster (bilinear).
static int raster_tolerance_dots(const cv::Mat1b& key_ink, const cv::Mat1b& share_ink, const cv::Mat1f& secret, int k) {
    auto corr = [&](int dx, int dy) {
        cv::Mat1b moved(share_ink.size(), std::uint8_t(0));
        const cv::Rect all({0, 0}, share_ink.size());
        const cv::Rect to = all & (all + cv::Point(dx, dy));
        share_ink(to - cv::Point(dx, dy)).copyTo(moved(to));
        cv::Mat1f light, tone;
        cv::Mat1b(~(key_ink | moved)).convertTo(light, CV_32F, 1.0 / 255);
        cv::resize(secret, tone, light.size(), 0, 0, cv::INTER_LINEAR);
        cv::Scalar ma, sa, mb, sb;
        cv::meanStdDev(light, ma, sa);
        cv::meanStdDev(tone, mb, sb);
        return cv::Mat1f(light - ma[0]).dot(cv::Mat1f(tone - mb[0])) / (light.total() * sa[0] * sb[0]);
    };
    const double half = corr(0, 0) / 2;
    for (int d = 1; d <= 2 * k; ++d)
        for (cv::Point dir : {cv::Point(1, 0), cv::Point(-1, 0), cv::Point(0, 1), cv::Point(0, -1), cv::Point(1, 1),
                              cv::Point(-1, -1), cv::Point(1, -1), cv::Point(-1, 1)})
            if (corr(d * dir.x, d * dir.y) < half) return d - 1;
    return 2 * k;
}

TEST_CASE("the report's alignment tolerance is the one measured on the rasterised PDFs", "[job][magic_sheet]") {
    for (const std::string arrangement : {"plain", "tolerant"}) {
        INFO("arrangement " << arrangement);
        test::TempDir dir;
        const fs::path job = setup(dir, {24, 18});
        const int k = 6;
        std::string text = job_text("arrangement = \"" + arrangement + "\"\n", "gray", std::to_string(k));
        if (arrangement == "tolerant") text.replace(text.find("optimize = true"), 15, "optimize = false");
        test::write_file(job, text);
        const auto r = test::tessera("run '" + job.string() + "' --quiet");
        INFO(r.err);
        REQUIRE(r.exit_code == 0);
        const fs::path out = dir.path / "out";
        const auto profile = tessera::print::read_output_profile(dir.path / "output_profiles/tiny.toml");
        const auto layout = tessera::print::share_layout(profile, {24, 18}, k, {});
        const cv::Rect image(layout.image_left_px, layout.image_top_px, layout.image_width_px, layout.image_height_px);
        const auto key = raster_ink(out / "ms-common.pdf", dir.path / "r0", 1, image);
        const std::string report = test::read_file(out / "ms.report.json");
        const std::regex tolerance("\"alignment_tolerance_mm\": ([0-9.e-]+), \"alignment_tolerance_dots\": ([0-9]+)");
        auto it = std::sregex_iterator(report.begin(), report.end(), tolerance);
        for (int i = 1; i <= 2; ++i, ++it) {
            INFO("stack " << i);
            REQUIRE(it != std::sregex_iterator());
            const auto share = raster_ink(out / ("ms-share" + std::to_string(i) + ".pdf"), dir.path / ("r" + std::to_string(i)),
                                          1, image);
            cv::Mat1f secret;
            cv::imread((dir.path / ("secret" + std::to_string(i) + ".png")).string(), cv::IMREAD_GRAYSCALE)
                .convertTo(secret, CV_32F, 1.0 / 255);
            const int measured = raster_tolerance_dots(key[3], share[3], secret, k);
            CHECK(std::abs(std::stoi((*it)[2]) - measured) <= 1);
            CHECK(std::abs(std::stod((*it)[1]) - measured * 25.4 / 600) <= 25.4 / 600 + 1e-9);
            // The shifted preview exists for every stack.
            CHECK(fs::exists(out / ("ms-stack" + std::to_string(i) + "-shifted.png")));
        }
        CHECK(report.find("\"arrangement\": \"" + arrangement + "\"") != std::string::npos);
    }
}

TEST_CASE("alignment_mm chooses dots_per_subpixel, and warns when it is given short of it", "[job][magic_sheet]") {
    test::TempDir dir;
    const fs::path job = setup(dir, {20, 16});
    const std::regex chosen("\"dots_per_subpixel\": ([0-9]+), \"dots_per_subpixel_chosen\": (true|false)");
    const std::regex tolerance("\"alignment_tolerance_mm\": ([0-9.e-]+)");
    auto run = [&](const std::string& text) {
        test::write_file(job, text);
        const auto r = test::tessera("run '" + job.string() + "' --quiet");
        INFO(r.err);
        REQUIRE(r.exit_code == 0);
        return test::read_file(dir.path / "out/ms.report.json");
    };
    auto worst = [&](const std::string& report) {
        double t = 1e9;
        for (auto it = std::sregex_iterator(report.begin(), report.end(), tolerance); it != std::sregex_iterator(); ++it)
            t = std::min(t, std::stod((*it)[1]));
        return t;
    };
    std::smatch m;
    const std::string report = run(job_text("alignment_mm = 0.08\n", "gray", ""));
    REQUIRE(std::regex_search(report, m, chosen));
    const int k = std::stoi(m[1]);
    CHECK(m[2] == "true");
    CHECK(worst(report) >= 0.08);
    CHECK(report.find("\"warnings\": []") != std::string::npos);
    // One dot per subpixel less falls short, and given explicitly it is written with a warning.
    const std::string fewer = run(job_text("alignment_mm = 0.08\n", "gray", std::to_string(k - 1)));
    REQUIRE(std::regex_search(fewer, m, chosen));
    CHECK(m[2] == "false");
    CHECK(worst(fewer) < 0.08);
    CHECK(fewer.find(std::to_string(k) + " dots per subpixel reach it") != std::string::npos);
}

TEST_CASE("a campaign: one key and ten picture sheets, every stack shows its own secret", "[job][magic_sheet]") {
    test::TempDir dir;
    const cv::Size size(36, 28);
    const fs::path job = setup(dir, size);
    std::string shares, secrets;
    std::vector<cv::Mat1f> secret_tone, cover_tone;
    auto grey = [](const cv::Mat& m) {
        cv::Mat g;
        cv::cvtColor(m, g, cv::COLOR_BGR2GRAY);
        cv::Mat1f f;
        g.convertTo(f, CV_32F, 1.0 / 255);
        return f;
    };
    for (int i = 0; i < 10; ++i) {
        // Secrets: random black and white 4x4 cells, a different draw each (distinct pictures).
        cv::Mat s(size, CV_8UC3), c(size, CV_8UC3);
        cv::RNG draw(100 + i);
        for (int y = 0; y < size.height; y += 4)
            for (int x = 0; x < size.width; x += 4)
                s(cv::Rect(x, y, 4, 4) & cv::Rect({0, 0}, size)).setTo(cv::Scalar::all(draw.uniform(0, 2) * 255));
        for (int y = 0; y < size.height; ++y)
            for (int x = 0; x < size.width; ++x)
                c.at<cv::Vec3b>(y, x) = cv::Vec3b::all(uchar(128 + 100 * std::sin((x * (i + 1) + y * (10 - i)) * 0.07)));
        const std::string n = std::to_string(i + 1);
        write_png(dir.path / ("s" + n + ".png"), s);
        write_png(dir.path / ("c" + n + ".png"), c);
        shares += (i ? ", \"c" : "\"c") + n + ".png\"";
        secrets += (i ? ", \"s" : "\"s") + n + ".png\"";
        secret_tone.push_back(grey(s));
        cover_tone.push_back(grey(c));
    }
    test::write_file(job, "version = 1\noutput_dir = \"out\"\nseed = 9\n\n[[magic_sheet]]\nname = \"ms\"\n"
                          "common = \"common.png\"\nshares = [" + shares + "]\nsecrets = [" + secrets +
                              "]\nprofile = \"tiny\"\ndots_per_subpixel = 1\n");
    const auto r = test::tessera("run '" + job.string() + "' --quiet");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(test::list_files(dir.path / "out").size() == 11 * 2 + 10 * 2 + 1);
    auto corr = [](const cv::Mat1f& a, const cv::Mat1f& b) {
        cv::Scalar ma, sa, mb, sb;
        cv::meanStdDev(a, ma, sa);
        cv::meanStdDev(b, mb, sb);
        return cv::Mat1f(a - ma[0]).dot(cv::Mat1f(b - mb[0])) / (a.total() * sa[0] * sb[0]);
    };
    for (int i = 0; i < 10; ++i) {
        INFO("stack " << i + 1);
        // The stack preview, light averaged over each input pixel's block.
        cv::Mat1f cells;
        cv::resize(grey(cv::imread((dir.path / "out" / ("ms-stack" + std::to_string(i + 1) + ".png")).string())),
                   cells, size, 0, 0, cv::INTER_AREA);
        const double own = corr(cells, secret_tone[i]);
        double others = -1;
        for (int j = 0; j < 10; ++j) {
            if (j != i) others = std::max(others, corr(cells, secret_tone[j]));
            others = std::max(others, corr(cells, cover_tone[j]));
        }
        CHECK(own >= 0.4);
        CHECK(own >= others + 0.2);
    }
}

TEST_CASE("examples/magic-sheet.toml: every sheet's preview has MSSIM >= 0.50 against its cover", "[job][magic_sheet]") {
    test::TempDir dir;
    const fs::path example = test::source_dir() / "examples";
    const auto r = test::tessera("run '" + (example / "magic-sheet.toml").string() + "' --quiet --out '" +
                                 dir.path.string() + "'");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const std::pair<const char*, const char*> sheets[] = {
        {"magic-common.png", "sun.png"}, {"magic-share1.png", "waves.png"}, {"magic-share2.png", "tiles.png"}};
    for (const auto& [preview, cover] : sheets) {
        INFO(preview);
        // The preview is the printed sheet, one pixel per subpixel (the PDF tests show it bit for bit).
        cv::Mat1f sheet;
        cv::imread((dir.path / preview).string(), cv::IMREAD_GRAYSCALE).convertTo(sheet, CV_32F, 1.0 / 255);
        const cv::Mat1f tone =
            tessera::evcs::input_plane(tessera::job::read_input_image(example / "images" / cover, {}), tessera::evcs::kLuma);
        CHECK(tessera::evcs::sheet_quality(sheet, tone).mssim >= 0.50);
    }
}

TEST_CASE("magic sheet runs are byte-identical", "[job][magic_sheet]") {
    for (const char* extra : {"", "arrangement = \"tolerant\"\n"}) {
        INFO(extra);
        test::TempDir dir;
        const fs::path job = setup(dir, {24, 18});
        std::string text = job_text(extra, "gray");
        if (*extra) text.replace(text.find("optimize = true\n"), 16, "");  // the tolerant default: false
        test::write_file(job, text);
        REQUIRE(test::tessera("run '" + job.string() + "' --quiet --out '" + (dir.path / "a").string() + "'").exit_code ==
                0);
        REQUIRE(test::tessera("run '" + job.string() + "' --quiet --jobs 1 --out '" + (dir.path / "b").string() + "'")
                    .exit_code == 0);
        const auto files = test::list_files(dir.path / "a");
        CHECK(files.size() == 11);
        CHECK(files == test::list_files(dir.path / "b"));
        for (const auto& f : files) CHECK(test::read_file(dir.path / "a" / f) == test::read_file(dir.path / "b" / f));
    }
}

TEST_CASE("bad magic sheets give one positioned line, exit 2 and no output", "[job][magic_sheet][errors]") {
    test::TempDir dir;
    const fs::path job = setup(dir);
    test::write_file(dir.path / "corrupt.png", "\x89PNG\r\n\x1a\n this is not a PNG");
    cv::Mat odd(27, 33, CV_8UC3, cv::Scalar(1, 2, 3));
    write_png(dir.path / "other-size.png", odd);
    cv::Mat big(300, 300, CV_8UC3, cv::Scalar(1, 2, 3));
    write_png(dir.path / "big.png", big);
    auto with = [](std::string text, const std::string& from, const std::string& to) {
        return text.replace(text.find(from), from.size(), to);
    };
    struct Case {
        const char* what;
        std::string job;
        int line;
        const char* word;
    };
    const std::vector<Case> cases = {
        {"missing image", with(job_text(), "cover2.png", "nope.png"), 8, "no such file"},
        {"corrupt PNG", with(job_text(), "secret2.png", "corrupt.png"), 9, "cannot read image"},
        {"mismatched sizes", with(job_text(), "cover1.png", "other-size.png"), 8, "one size"},
        {"too big for the page",
         with(job_text(),
              "\"common.png\"\nshares = [\"cover1.png\", \"cover2.png\"]\nsecrets = [\"secret1.png\", \"secret2.png\"]",
              "\"big.png\"\nshares = [\"big.png\", \"big.png\"]\nsecrets = [\"big.png\", \"big.png\"]"),
         12, "largest input that fits"},
        {"dots_per_subpixel = 0", with(job_text(), "dots_per_subpixel = 1", "dots_per_subpixel = 0"), 14,
         "dots_per_subpixel"},
        {"alignment_mm = 0", job_text("alignment_mm = 0\n", "color", ""), 14, "positive"},
        {"alignment_mm beyond the page", job_text("alignment_mm = 5\n", "color", ""), 14, "more than"},
        {"not fitting the page at the tolerance asked", job_text("alignment_mm = 0.15\n", "gray", ""), 14,
         "largest input that fits"},
        {"not fitting, with the arrangement that would", job_text("alignment_mm = 0.15\n", "gray", ""), 14,
         "or arrangement = \"tolerant\""},
        {"too few secrets", with(job_text(), "\"secret1.png\", \"secret2.png\"", "\"secret1.png\""), 9,
         "one secret per share"},
        {"unknown mode", with(job_text(), "\"color\"", "\"sepia\""), 10, "expected one of"},
        {"unknown key", job_text("size = 3\n"), 14, "unknown key 'size'"},
        {"unknown profile", with(job_text(), "\"tiny\"", "\"huge\""), 12, "no output profile"},
        {"dpi off the grid", job_text("dpi = 601\n"), 14, "whole device pixels"},
        {"halftone for binary images", job_text("halftone = \"zhou-fang\"\n", "binary"), 14, "does not apply"},
        {"unknown halftone", job_text("halftone = \"floyd\"\n"), 14, "expected one of"},
        {"unknown arrangement", job_text("arrangement = \"woven\"\n"), 14, "expected one of"},
        {"an arrangement the optimiser would undo", job_text("arrangement = \"tolerant\"\n"), 11, "cannot be true"},
    };
    for (const auto& c : cases) {
        INFO(c.what << "\n" << c.job);
        test::write_file(job, c.job);
        const auto before = test::list_files(dir.path);
        const auto r = test::tessera("run '" + job.string() + "' --quiet");
        INFO("stderr: " << r.err);
        CHECK(r.exit_code == 2);
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
        const std::regex positioned("^" + job.string() + ":(\\d+):\\d+: .+\n$");
        std::smatch m;
        const bool has_pos = std::regex_match(r.err, m, positioned);
        CHECK(has_pos);
        if (has_pos) CHECK(std::stoi(m[1]) == c.line);
        CHECK(r.err.find(c.word) != std::string::npos);
        CHECK(test::list_files(dir.path) == before);
    }
    // The arrangement the refusal names needs about 0.6 times the dots per subpixel.
    auto needed = [&](const std::string& text) {
        test::write_file(job, text);
        const auto r = test::tessera("run '" + job.string() + "' --quiet");
        INFO("stderr: " << r.err);
        std::smatch m;
        REQUIRE(std::regex_search(r.err, m, std::regex("needs ([0-9]+) dots per subpixel")));
        return std::stoi(m[1]);
    };
    std::string tolerant = job_text("alignment_mm = 0.15\narrangement = \"tolerant\"\n", "gray", "");
    tolerant.replace(tolerant.find("optimize = true"), 15, "optimize = false");
    const int plain = needed(job_text("alignment_mm = 0.15\n", "gray", "")), widened = needed(tolerant);
    INFO("plain " << plain << ", tolerant " << widened << " dots per subpixel");
    CHECK(10 * widened <= 7 * plain);
}

TEST_CASE("every sheet and copy of a set carries the same registration strip and zone plate", "[job][magic_sheet]") {
    test::TempDir dir;
    const fs::path job = setup(dir, {60, 40});
    test::write_file(job, job_text("", "gray", "5"));
    const auto r = test::tessera("run '" + job.string() + "' --quiet");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const auto profile = tessera::print::read_output_profile(dir.path / "output_profiles/tiny.toml");
    const auto strip = tessera::print::registration_strip(tessera::print::share_layout(profile, {60, 40}, 5, {}), profile);
    REQUIRE(strip.pairs > 0);
    REQUIRE(strip.zone_plate.area() > 0);
    for (const char* sheet : {"common", "share1", "share2"})
        for (int page : {1, 2}) {
            INFO(sheet << " copy " << page);
            const auto ink = raster_ink(dir.path / "out" / ("ms-" + std::string(sheet) + ".pdf"),
                                        dir.path / ("r-" + std::string(sheet)), page, strip.rect);
            CHECK(cv::countNonZero((ink[3] / 255) != strip.ink) == 0);
            CHECK(cv::countNonZero(ink[3](strip.zone_plate)) > strip.zone_plate.area() / 3);
        }
}

TEST_CASE("Magic Sheet PDFs and PNGs record how they were made", "[job][magic_sheet][provenance]") {
    test::TempDir dir;
    const fs::path job = setup(dir, {24, 18});
    test::write_file(job, job_text("", "binary"));
    REQUIRE(test::tessera("run '" + job.string() + "' --quiet").exit_code == 0);
    const fs::path out = dir.path / "out";
    const auto info = test::run("pdfinfo '" + (out / "ms-share1.pdf").string() + "'");
    CHECK(info.out.find("Subject:         Tessera " TESSERA_VERSION "; job job.toml; section magic_sheet/ms; seed 4; hash ") !=
          std::string::npos);
    CHECK(info.out.find("PDF/X") == std::string::npos);  // film sheets declare no output intent
    const auto meta = test::run("pdfinfo -meta '" + (out / "ms-common.pdf").string() + "'");
    CHECK(meta.out.find("<tessera:section>magic_sheet/ms</tessera:section>") != std::string::npos);
    CHECK(meta.out.find("<tessera:seed>4</tessera:seed>") != std::string::npos);
    for (const char* png : {"ms-common.png", "ms-share2.png", "ms-stack1.png"})
        CHECK(test::read_file(out / png).find(std::string("tessera:section") + '\0' + "magic_sheet/ms") != std::string::npos);
}
