// The memory budget (--max-memory): every section's need is estimated before any work, a section
// over the budget is refused with one message saying how much it would need (exit 2, nothing
// written); sections running at once share the budget; PDF pages stay within 14,400 pt.
#include <sys/resource.h>

#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <regex>

#include "support.hpp"

namespace fs = std::filesystem;

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

std::string leaf() { return (test::shared_dir() / "elements/twemoji/leaf.svg").string(); }

std::string tile(const std::string& name, double w, double h, const std::string& formats, double element_mm) {
    return "[[tile]]\nname = \"" + name + "\"\nsize_mm = [" + std::to_string(w) + ", " + std::to_string(h) +
           "]\ndpi = 72\nformats = [" + formats + "]\n[[tile.class]]\nelement = \"" + leaf() +
           "\"\nsize_mm = " + std::to_string(element_mm) + "\n";
}

std::string job(const std::string& sections) { return "version = 1\noutput_dir = \"out\"\n" + sections; }

// The estimates of a dry run's JSON summary, in section order.
std::vector<double> estimates(const std::string& json) {
    std::vector<double> v;
    const std::regex memory("\"memory_bytes\": ([0-9]+)");
    for (std::sregex_iterator it(json.begin(), json.end(), memory), end; it != end; ++it) v.push_back(std::stod((*it)[1]));
    return v;
}

}  // namespace

TEST_CASE("estimates grow with what a section asks for", "[job][budget]") {
    test::TempDir dir;
    test::write_file(dir.path / "j.toml", job(tile("small", 200, 200, "\"svg\"", 4) + tile("big", 400, 400, "\"svg\"", 4) +
                                                tile("raster", 400, 400, "\"png\"", 4)));
    const auto r = test::tessera("run " + q(dir.path / "j.toml") + " --dry-run --json");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const auto e = estimates(r.out);
    REQUIRE(e.size() == 3);
    // Four times the area: four times the samples and the SVG Cairo records, over the process's own.
    const double base = 40 << 20;  // kBaseMemory (estimate.hpp)
    CHECK((e[1] - base) / (e[0] - base) > 3.5);
    CHECK((e[1] - base) / (e[0] - base) < 4.5);
    CHECK(e[2] < e[1]);  // a raster is drawn in bands, an SVG page is held whole
    CHECK(r.out.find("\"output_bytes\": ") != std::string::npos);
    const auto text = test::tessera("run " + q(dir.path / "j.toml") + " --dry-run");
    CHECK(text.out.find("tile/big: would write (needs about ") != std::string::npos);
    CHECK(!fs::exists(dir.path / "out"));
}

TEST_CASE("a section over --max-memory is refused before any work, saying what it would need", "[job][budget]") {
    test::TempDir dir;
    const fs::path j = dir.path / "j.toml";
    test::write_file(j, job(tile("ok", 40, 30, "\"png\"", 6) + tile("huge", 2000, 2000, "\"svg\", \"pdf\"", 3)));
    const auto dry = test::tessera("run " + q(j) + " --dry-run --json");
    REQUIRE(dry.exit_code == 0);
    const auto e = estimates(dry.out);
    REQUIRE(e.size() == 2);

    // Just enough passes; a MiB less is refused at the section's name, with the estimate.
    const auto enough = test::tessera("run " + q(j) + " --dry-run --max-memory " + std::to_string(std::llround(e[1]) + 1));
    INFO(enough.err);
    CHECK(enough.exit_code == 0);
    const auto less = test::tessera("run " + q(j) + " -q --max-memory " + std::to_string(std::llround(e[1]) - (1 << 20)));
    INFO(less.err);
    CHECK(less.exit_code == 2);
    CHECK(std::count(less.err.begin(), less.err.end(), '\n') == 1);
    CHECK(less.err.rfind(j.string() + ":12:", 0) == 0);  // the name of [[tile]] "huge"
    CHECK(less.err.find("tile 'huge' would need about ") != std::string::npos);
    CHECK(less.err.find("of memory (and about ") != std::string::npos);
    CHECK(less.err.find("--max-memory allows") != std::string::npos);
    CHECK(!fs::exists(dir.path / "out"));  // not even the section that fits ran

    // The probe's 10 m tile of ~5 million elements in SVG: refused at once, not after minutes.
    test::write_file(j, job(tile("roll", 10000, 10000, "\"svg\"", 6)));
    const auto roll = test::tessera("run " + q(j) + " -q --max-memory 8G");
    INFO(roll.err);
    CHECK(roll.exit_code == 2);
    CHECK(std::regex_search(roll.err, std::regex("would need about [0-9.]+ (GiB|TiB)")));
    CHECK(!fs::exists(dir.path / "out"));
}

TEST_CASE("colorings and magic sheets are estimated and refused too", "[job][budget]") {
    test::TempDir dir;
    const fs::path examples = test::source_dir() / "examples";
    // The ten-share campaign at 1200 dpi needs well over 100 MiB (measured: 156 MB).
    const auto campaign = test::tessera("run " + q(examples / "magic-campaign.toml") + " -q --out " + q(dir.path / "c") +
                                        " --max-memory 100M");
    INFO(campaign.err);
    CHECK(campaign.exit_code == 2);
    CHECK(campaign.err.find("magic_sheet 'campaign' would need about ") != std::string::npos);
    CHECK(campaign.err.find("100.0 MiB --max-memory allows") != std::string::npos);
    CHECK(!fs::exists(dir.path / "c"));

    const std::string coloring = "version = 1\n[[coloring]]\nname = \"big\"\ntemplate = \"" +
                                 (test::source_dir() / "templates/argyle.png").string() +
                                 "\"\npalette = [\"#264653\", \"#2A9D8F\", \"#E9C46A\", \"#F4F1DE\"]\nformats = [\"png\"]\n"
                                 "size_mm = [2000, 2000]\ndpi = 100\n";  // 7874 x 7874 px, drawn whole
    test::write_file(dir.path / "c.toml", coloring);
    const auto refused = test::tessera("run " + q(dir.path / "c.toml") + " -q --max-memory 256M");
    INFO(refused.err);
    CHECK(refused.exit_code == 2);
    CHECK(refused.err.find("coloring 'big' would need about ") != std::string::npos);
    CHECK(test::tessera("run " + q(dir.path / "c.toml") + " --dry-run --max-memory 1G").exit_code == 0);
    CHECK(!fs::exists(dir.path / "out"));
}

TEST_CASE("the memory budget takes sizes (--max-memory 4G) and refuses anything else", "[job][budget]") {
    test::TempDir dir;
    test::write_file(dir.path / "j.toml", job(tile("t", 40, 30, "\"png\"", 6)));
    for (const std::string ok : {"4G", "512M", "1.5GiB", "200MB", "100000000", "2t"}) {
        INFO(ok);
        CHECK(test::tessera("run " + q(dir.path / "j.toml") + " --dry-run --max-memory " + ok).exit_code == 0);
    }
    for (const std::string bad : {"abc", "0", "-5G", "1K", "4X", "4GG", "nan", "''"}) {
        const auto r = test::tessera("run " + q(dir.path / "j.toml") + " -q --max-memory " + bad);
        INFO(bad << "\n" << r.err);
        CHECK(r.exit_code == 2);
        CHECK(r.err.find("--max-memory") != std::string::npos);
        CHECK(r.err.find("expected a size such as 4G") != std::string::npos);
    }
    CHECK(!fs::exists(dir.path / "out"));
}

TEST_CASE("sections that do not fit the budget together run one after another, with the same bytes", "[job][budget]") {
    test::TempDir dir;
    const std::string sections = tile("a", 120, 90, "\"svg\"", 5) + tile("b", 120, 90, "\"svg\"", 5);
    test::write_file(dir.path / "j.toml", job(sections));
    const auto dry = test::tessera("run " + q(dir.path / "j.toml") + " --dry-run --json");
    const auto e = estimates(dry.out);
    REQUIRE(e.size() == 2);
    // Room for one section at a time only: --jobs 2 must neither deadlock nor refuse.
    const std::string budget = std::to_string(std::llround(e[0] * 1.2));
    const auto together = test::tessera("run " + q(dir.path / "j.toml") + " -q --jobs 2 --max-memory " + budget);
    INFO(together.err);
    REQUIRE(together.exit_code == 0);
    const std::string a = test::read_file(dir.path / "out/a.svg"), b = test::read_file(dir.path / "out/b.svg");
    REQUIRE(test::tessera("run " + q(dir.path / "j.toml") + " -q --force --jobs 1").exit_code == 0);
    CHECK(test::read_file(dir.path / "out/a.svg") == a);
    CHECK(test::read_file(dir.path / "out/b.svg") == b);
}

TEST_CASE("PDF pages stay within 14,400 pt: larger tiles and colorings are refused in PDF", "[job][budget]") {
    test::TempDir dir;
    const fs::path j = dir.path / "j.toml";
    // 5080 mm is 14,400 pt exactly: written, and the page says so.
    test::write_file(j, job(tile("widest", 5080, 100, "\"pdf\"", 30)));
    const auto ok = test::tessera("run " + q(j) + " -q");
    INFO(ok.err);
    REQUIRE(ok.exit_code == 0);
    const auto info = test::run("pdfinfo " + q(dir.path / "out/widest.pdf"));
    CHECK(info.out.find("14400 x 283.465 pts") != std::string::npos);
    CHECK(test::run("qpdf --check " + q(dir.path / "out/widest.pdf")).exit_code == 0);

    const auto before = test::list_files(dir.path);
    test::write_file(j, job(tile("wider", 5100, 100, "\"png\", \"pdf\"", 90)));
    const auto refused = test::tessera("run " + q(j) + " -q");
    INFO(refused.err);
    CHECK(refused.exit_code == 2);
    CHECK(refused.err.rfind(j.string() + ":5:", 0) == 0);  // size_mm
    CHECK(refused.err.find("PDF page of 14457 x 283 pt, more than the 14400 pt") != std::string::npos);
    test::write_file(j, job(tile("wider", 5100, 100, "\"png\"", 90)));  // without PDF: fine
    CHECK(test::tessera("run " + q(j) + " --dry-run").exit_code == 0);

    test::write_file(j, "version = 1\n[[coloring]]\nname = \"c\"\ntemplate = \"" + (test::source_dir() / "templates/argyle.png").string() +
                            "\"\npalette = [\"#264653\", \"#2A9D8F\", \"#E9C46A\", \"#F4F1DE\"]\nformats = [\"pdf\"]\n"
                            "size_mm = [6000, 100]\ndpi = 10\n");
    const auto coloring = test::tessera("run " + q(j) + " -q");
    INFO(coloring.err);
    CHECK(coloring.exit_code == 2);
    CHECK(coloring.err.find("'size_mm' gives a PDF page of 17008 x 283 pt") != std::string::npos);
    CHECK(test::list_files(dir.path) == before);
}

TEST_CASE("a decompression-bomb PNG input is refused before it is decoded", "[job][budget]") {
    test::TempDir dir;
    // 16000 x 16000 1-bit zeros (256 megapixels, 1 GiB as RGBA) deflated into a few tens of KiB.
    const auto made = test::run("cd " + q(dir.path) + " && python3 -c \"import struct, zlib\n"
                                "def chunk(t, d): return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d))\n"
                                "row = bytes(2001)\n"
                                "idat = zlib.compress(row * 16000, 9)\n"
                                "png = b'\\\\x89PNG\\\\r\\\\n\\\\x1a\\\\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', 16000, 16000, 1, 0, 0, 0, 0))"
                                " + chunk(b'IDAT', idat) + chunk(b'IEND', b'')\n"
                                "open('bomb.png', 'wb').write(png)\"");
    INFO(made.err);
    REQUIRE(made.exit_code == 0);
    REQUIRE(fs::file_size(dir.path / "bomb.png") < 200000);
    const fs::path j = dir.path / "j.toml";
    test::write_file(j, job(tile("t", 40, 30, "\"png\"", 6) + "[tile.density]\nmap = \"bomb.png\"\n"));
    const auto r = test::tessera("run " + q(j) + " -q");
    INFO(r.err);
    CHECK(r.exit_code == 2);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(r.err.rfind(j.string() + ":12:", 0) == 0);
    CHECK(r.err.find("declares 16000x16000 pixels, more than 100 megapixels") != std::string::npos);
    CHECK(!fs::exists(dir.path / "out"));
}

TEST_CASE("a Magic Sheet set's memory estimate bounds its measured peak", "[job][budget]") {
    // A 1024 x 1024 grey set (two shares, unoptimised): estimated 1.4 times its peak (95 MiB)
    // on the machine that calibrated it (bench/estimate_bench.cpp prints more sizes).
    test::TempDir dir;
    for (const char* n : {"camera", "moon", "astronaut", "text", "horse"}) {
        cv::Mat m = cv::imread((test::shared_dir() / "images" / (std::string(n) + ".png")).string(), cv::IMREAD_GRAYSCALE);
        cv::resize(m, m, {1024, 1024}, 0, 0, cv::INTER_CUBIC);
        REQUIRE(cv::imwrite((dir.path / (std::string(n) + ".png")).string(), m));
    }
    test::write_file(dir.path / "j.toml",
                     job("[[magic_sheet]]\nname = \"m\"\ncommon = \"camera.png\"\nshares = [\"moon.png\", "
                         "\"astronaut.png\"]\nsecrets = [\"text.png\", \"horse.png\"]\nmode = \"gray\"\n"
                         "optimize = false\ndots_per_subpixel = 1\n"));
    const auto dry = test::tessera("run " + q(dir.path / "j.toml") + " --dry-run --json");
    REQUIRE(dry.exit_code == 0);
    const auto e = estimates(dry.out);
    REQUIRE(e.size() == 1);
    const auto r = test::tessera("run " + q(dir.path / "j.toml") + " -q");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    // The largest child's peak (tessera replaces itself by tessera-render; the shell waits for
    // it). A child forked from this process starts with this process's pages counted, so the
    // figure is the run's only when it is above this process's own peak.
    struct rusage self {}, children {};
    getrusage(RUSAGE_SELF, &self);
    getrusage(RUSAGE_CHILDREN, &children);
    const double peak = children.ru_maxrss * 1024.0;  // kilobytes on Linux
    INFO("estimate " << e[0] / (1 << 20) << " MiB, peak " << peak / (1 << 20) << " MiB, this process "
                     << self.ru_maxrss / 1024.0 << " MiB");
    REQUIRE(children.ru_maxrss > self.ru_maxrss);
    CHECK(e[0] >= peak);
}
