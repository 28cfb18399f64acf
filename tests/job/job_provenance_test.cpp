// Provenance: every tile output records the job file, section, seed, Tessera version and a hash
// of the section and its inputs (PDF Info and XMP, SVG <metadata>, PNG tEXt, TIFF ImageDescription
// and Software), and every report JSON the same values in its "provenance" object; the
// hash follows the inputs' bytes and the section's keys, and reruns stay byte-identical.
#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>

#include <regex>

#include "support.hpp"

namespace {

std::string job_text(const std::filesystem::path& element, const std::string& extra = "") {
    return "version = 1\nseed = 5\n[[tile]]\nname = \"t\"\nsize_mm = [30, 20]\ndpi = 50\n"
           "formats = [\"pdf\", \"png\", \"tiff\", \"svg\"]\n" + extra + "[[tile.class]]\nelement = \"" + element.string() +
           "\"\nsize_mm = 5\n";
}

std::string hash_in(const std::string& bytes) {
    std::smatch m;
    const std::regex re("hash ([0-9a-f]{16})");
    REQUIRE(std::regex_search(bytes, m, re));
    return m[1];
}

}  // namespace

TEST_CASE("tile outputs record how they were made", "[job][provenance]") {
    test::TempDir dir;
    const auto leaf = test::shared_dir() / "elements/twemoji/leaf.svg";
    test::write_file(dir.path / "leaf.svg", test::read_file(leaf));
    // Every run writes the job file a.toml (the name is recorded) and outputs into its own folder.
    const auto run = [&](const std::string& out, const std::string& text) {
        test::write_file(dir.path / "a.toml", text);
        REQUIRE(test::tessera("run '" + (dir.path / "a.toml").string() + "' --quiet --out '" + (dir.path / out).string() + "'")
                    .exit_code == 0);
        return dir.path / out;
    };
    const auto a = run("a", job_text(dir.path / "leaf.svg"));
    const std::string png = test::read_file(a / "t.png");
    const std::string tiff = test::read_file(a / "t.tiff");
    const std::string hash = hash_in(tiff);
    // PNG tEXt chunks: keyword, NUL, text.
    for (const std::string& field : {std::string("tessera:job") + '\0' + "a.toml", std::string("tessera:section") + '\0' + "tile/t",
                                     std::string("tessera:seed") + '\0' + "5", std::string("tessera:version") + '\0' + TESSERA_VERSION,
                                     std::string("tessera:hash") + '\0' + hash, std::string("Software") + '\0' + "Tessera " TESSERA_VERSION})
        CHECK(png.find(field) != std::string::npos);
    // The preview records it too (as do flow PNGs, colouring overviews and Magic Sheet previews).
    CHECK(test::read_file(a / "t-preview.png").find(std::string("tessera:hash") + '\0' + hash) != std::string::npos);
    const std::string line = "Tessera " TESSERA_VERSION "; job a.toml; section tile/t; seed 5; hash " + hash;
    const auto info = test::run("tiffinfo '" + (a / "t.tiff").string() + "'");
    CHECK(info.out.find("ImageDescription: " + line) != std::string::npos);
    CHECK(info.out.find("Software: Tessera " TESSERA_VERSION) != std::string::npos);
    const auto pdf = test::run("pdfinfo '" + (a / "t.pdf").string() + "'");
    CHECK(pdf.out.find("Subject:         " + line) != std::string::npos);
    CHECK(pdf.out.find("tessera:hash=" + hash) != std::string::npos);

    // XMP in the PDF and in the SVG's <metadata>, read back with pdfinfo and xmllint.
    CHECK(test::run("pdfinfo -meta '" + (a / "t.pdf").string() + "'").out.find("<tessera:hash>" + hash + "</tessera:hash>") !=
          std::string::npos);
    const std::string xpath = "xmllint --xpath \"//*[local-name()='metadata']//*[local-name()='hash' or local-name()='section' "
                              "or local-name()='job' or local-name()='seed' or local-name()='version']/text()\" '" +
                              (a / "t.svg").string() + "'";
    const auto svg = test::run(xpath);
    CHECK(svg.exit_code == 0);
    CHECK(svg.out == "a.toml\ntile/t\n5\n" TESSERA_VERSION "\n" + hash + "\n");

    // Same job again: same bytes. Another seed only changes the seed field; an edited input or
    // key changes the hash.
    const auto again = run("again", job_text(dir.path / "leaf.svg"));
    for (const char* f : {"t.pdf", "t.png", "t.tiff", "t.svg"}) CHECK(test::read_file(again / f) == test::read_file(a / f));
    test::write_file(dir.path / "leaf.svg", test::read_file(leaf) + "<!-- edited -->\n");
    CHECK(hash_in(test::read_file(run("edited", job_text(dir.path / "leaf.svg")) / "t.tiff")) != hash);
    test::write_file(dir.path / "leaf.svg", test::read_file(leaf));
    CHECK(hash_in(test::read_file(run("restored", job_text(dir.path / "leaf.svg")) / "t.tiff")) == hash);
    CHECK(hash_in(test::read_file(run("keyed", job_text(dir.path / "leaf.svg", "background = \"#EEEEEE\"\n")) / "t.tiff")) != hash);
}

namespace {

// The "provenance" object of a report JSON, read with Python's json module: software, job,
// section, seed, hash, one a line, after the report's last top-level key.
std::string report_provenance(const std::filesystem::path& report) {
    const auto r = test::run("python3 -c 'import json, sys\nd = json.load(open(sys.argv[1]))\np = d[\"provenance\"]\n"
                             "print(list(d)[-1], p[\"software\"], p[\"job\"], p[\"section\"], p[\"seed\"], p[\"hash\"], "
                             "sep=\"\\n\")' '" + report.string() + "'");
    INFO(report.string() << ": " << r.err);
    REQUIRE(r.exit_code == 0);
    return r.out;
}

// A job with a report of every kind: a tile's sheet report, a colouring's colorings.json and a
// Magic Sheet's report.json.
std::string reports_job(int seed) {
    return "version = 1\nseed = " + std::to_string(seed) +
           "\n[[tile]]\nname = \"t\"\nsize_mm = [20, 20]\ndpi = 50\nformats = [\"pdf\", \"png\"]\n"
           "[tile.sheet]\nwidth_mm = 60\nlength_mm = 40\n[[tile.class]]\nelement = \"leaf.svg\"\nsize_mm = 5\n"
           "[[coloring]]\nname = \"c\"\ntemplate = \"" + (test::source_dir() / "templates/polka-dots.svg").string() +
           "\"\npalette = [\"#E9C46A\", \"#264653\", \"#2A9D8F\"]\nformats = [\"pdf\", \"png\"]\nsize_mm = [30, 30]\ndpi = 50\n"
           "[[magic_sheet]]\nname = \"ms\"\ncommon = \"common.png\"\nshares = [\"cover.png\"]\nsecrets = [\"secret.png\"]\n"
           "mode = \"binary\"\noptimize = false\nprofile = \"tiny\"\ndots_per_subpixel = 1\n";
}

}  // namespace

TEST_CASE("every report JSON carries the provenance its PDFs and PNGs carry", "[job][provenance]") {
    test::TempDir dir;
    test::write_file(dir.path / "leaf.svg", test::read_file(test::shared_dir() / "elements/twemoji/leaf.svg"));
    std::filesystem::create_directories(dir.path / "output_profiles");
    test::write_file(dir.path / "output_profiles/tiny.toml",
                     "name = \"tiny\"\nmedia = \"transparency\"\npage_size_pt = [144, 126]\ndpi = 600\nmargin_pt = 36\n");
    const auto image = [&](const char* name, int (*white)(int, int)) {
        cv::Mat1b m(12, 16);
        for (int y = 0; y < m.rows; ++y)
            for (int x = 0; x < m.cols; ++x) m(y, x) = white(x, y) ? 255 : 0;
        REQUIRE(cv::imwrite((dir.path / name).string(), m));
    };
    image("common.png", [](int x, int y) { return (x + y) % 2; });
    image("cover.png", [](int x, int) { return int(x < 8); });
    image("secret.png", [](int, int y) { return int(y < 6); });
    const auto run = [&](const std::string& out, int seed) {
        test::write_file(dir.path / "r.toml", reports_job(seed));
        const auto r = test::tessera("run '" + (dir.path / "r.toml").string() + "' --quiet --out '" + (dir.path / out).string() + "'");
        INFO(r.err);
        REQUIRE(r.exit_code == 0);
        return dir.path / out;
    };
    struct Report {
        const char *file, *section, *pdf, *png;
    };
    const Report reports[] = {{"t.report.json", "tile/t", "t-sheet.pdf", "t-sheet.png"},
                              {"c.colorings.json", "coloring/c", "c-1.pdf", "c-overview.png"},
                              {"ms.report.json", "magic_sheet/ms", "ms-common.pdf", "ms-stack1.png"}};
    const auto a = run("a", 5), again = run("again", 5), reseeded = run("reseeded", 6);
    const std::vector<std::string> files = test::list_files(a);
    CHECK(test::list_files(again) == files);
    for (const std::string& f : files) CHECK(test::read_file(again / f) == test::read_file(a / f));
    for (const Report& r : reports) {
        INFO(r.file);
        const std::string record = report_provenance(a / r.file);
        // The same values as the PDF's Info and XMP (pdfinfo) and the PNG's tEXt chunks.
        const std::string info = test::run("pdfinfo '" + (a / r.pdf).string() + "'").out;
        const std::string hash = hash_in(info);
        CHECK(record == "provenance\nTessera " TESSERA_VERSION "\nr.toml\n" + std::string(r.section) + "\n5\n" + hash + "\n");
        CHECK(info.find("Subject:         Tessera " TESSERA_VERSION "; job r.toml; section " + std::string(r.section) +
                        "; seed 5; hash " + hash) != std::string::npos);
        const std::string xmp = test::run("pdfinfo -meta '" + (a / r.pdf).string() + "'").out;
        CHECK(xmp.find("<tessera:hash>" + hash + "</tessera:hash>") != std::string::npos);
        CHECK(xmp.find("<tessera:section>" + std::string(r.section) + "</tessera:section>") != std::string::npos);
        const std::string png = test::read_file(a / r.png);
        CHECK(png.find(std::string("tessera:hash") + '\0' + hash) != std::string::npos);
        CHECK(png.find(std::string("tessera:seed") + '\0' + "5") != std::string::npos);
        // Another seed: another seed and hash, the rest the same.
        const std::string other = report_provenance(reseeded / r.file);
        const std::string other_hash = hash_in(test::run("pdfinfo '" + (reseeded / r.pdf).string() + "'").out);
        CHECK(other_hash != hash);
        CHECK(other == "provenance\nTessera " TESSERA_VERSION "\nr.toml\n" + std::string(r.section) + "\n6\n" + other_hash + "\n");
    }
}
