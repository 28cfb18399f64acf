// The CLI contracts of docs/design.md that no other test called: --help on every command and
// verb, bad output paths and bad numbers on the command line as bad input (exit 2, one line on
// stderr, nothing written) rather than internal failures.
#include <catch2/catch.hpp>

#include <cstdlib>

#include "support.hpp"

namespace fs = std::filesystem;

namespace {

std::string quote(const fs::path& p) { return "'" + p.string() + "'"; }

const char* const kPalette = "'#1E8921 #1646AE #EACA08'";

}  // namespace

TEST_CASE("--help on every command and verb prints its usage on stdout and exits 0", "[cli][help]") {
    for (const char* command : {"", "run", "batch", "analyze", "palette", "palette rate", "palette eval", "palette train",
                                "palette suggest", "palette reorder", "palette customize", "palette export", "color",
                                "color rank", "color train", "color eval", "template", "template import"}) {
        INFO(command);
        const auto r = test::tessera(std::string(command) + " --help");
        CHECK(r.exit_code == 0);
        CHECK(r.err.empty());
        CHECK(r.out.rfind("Usage: tessera " + std::string(command), 0) == 0);
    }
    const auto v = test::tessera("--version");
    CHECK(v.exit_code == 0);
    CHECK(v.out == "tessera " TESSERA_VERSION "\n");
}

TEST_CASE("an output path that is a folder, or lies under a file, is bad input: exit 2, nothing written", "[cli][errors]") {
    test::TempDir dir;
    const fs::path folder = dir.path / "a-folder", file = dir.path / "a-file";
    fs::create_directories(folder);
    test::write_file(file, "x");
    const fs::path samples = dir.path / "s.csv", palettes = dir.path / "p.csv";
    test::write_file(samples, "# repeat=straight size_mm=10,10\nx_mm,y_mm,class,angle_deg,a_mm,b_mm\n1,2,0,0,1,1\n6,7,0,0,1,1\n");
    test::write_file(palettes, "c1,c2,c3\n#1E8921,#1646AE,#EACA08\n");
    const auto tile = test::source_dir() / "templates/argyle.png";
    const std::pair<std::string, fs::path> cases[] = {
        {"palette export --palette " + std::string(kPalette) + " --format gpl --out " + quote(folder), folder},
        {"palette rate --csv " + quote(palettes) + " --out " + quote(folder), folder},
        {"template import " + quote(tile) + " --colors 4 --out " + quote(folder), folder},
        {"template import " + quote(tile) + " --colors 4 --out " + quote(file / "t.png"), file},
        {"analyze " + quote(samples) + " --out " + quote(file), file},
        {"analyze " + quote(samples) + " --out " + quote(file / "deeper"), file},
    };
    for (const auto& [args, named] : cases) {
        INFO(args);
        const auto before = test::list_files(dir.path);
        const auto r = test::tessera(args);
        INFO(r.err);
        CHECK(r.exit_code == 2);
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
        CHECK(r.err.rfind(named.string() + ": is a ", 0) == 0);
        CHECK(test::list_files(dir.path) == before);
    }
}

TEST_CASE("negative seeds and thread counts on the command line are refused, not wrapped around", "[cli][errors]") {
    test::TempDir dir;
    const fs::path palettes = dir.path / "p.csv";
    test::write_file(palettes, "c1,c2,c3,rating\n#1E8921,#1646AE,#EACA08,3\n");
    for (const std::string& args : {"palette suggest --palette " + std::string(kPalette) + " --at 1 --seed -1",
                                   "palette rate --csv " + quote(palettes) + " --jobs -2",
                                   "palette train --data " + quote(palettes) + " --out " + quote(dir.path / "m") + " --seed -1"}) {
        INFO(args);
        const auto r = test::tessera(args);
        INFO(r.err);
        CHECK(r.exit_code == 2);
        CHECK(r.out.empty());
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
        CHECK(r.err.find("is invalid") != std::string::npos);
    }
    CHECK(test::list_files(dir.path) == std::vector<std::string>{"p.csv"});
}

TEST_CASE("analyze without a samples file says so, not which hidden option is missing", "[cli][errors]") {
    const auto r = test::tessera("analyze --json");
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find("no samples file given") != std::string::npos);
    CHECK(r.err.find("--samples") == std::string::npos);
}

TEST_CASE("a write that fails is an internal failure naming the file and why, and leaves nothing", "[cli][errors]") {
    test::TempDir dir;
    // Files of at most 1 KiB, and SIGXFSZ ignored (inherited through exec): a bigger write fails with EFBIG.
    const auto r = test::run("ulimit -f 1; trap '' XFSZ; '" + std::string(std::getenv("TESSERA_BIN")) + "' template import " +
                             quote(test::source_dir() / "templates/argyle.png") + " --colors 4 --out " + quote(dir.path / "t.png"));
    INFO(r.err);
    CHECK(r.exit_code == 1);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(r.err.find("cannot write " + (dir.path / "t.png").string()) != std::string::npos);
    CHECK(r.err.find(": File too large") != std::string::npos);
    CHECK(test::list_files(dir.path).empty());
}

TEST_CASE("analyze --out writes its pictures as a set: one that cannot be written leaves none of them", "[cli][errors]") {
    test::TempDir dir;
    const fs::path samples = dir.path / "s.csv", out = dir.path / "plots";
    test::write_file(samples, "# repeat=straight size_mm=10,10\nx_mm,y_mm,class,angle_deg,a_mm,b_mm\n1,2,0,0,1,1\n6,7,0,0,1,1\n");
    fs::create_directories(out / "s.radial.png");  // the second picture's name, taken by a folder
    const auto r = test::tessera("analyze " + quote(samples) + " --out " + quote(out));
    INFO(r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.err.rfind((out / "s.radial.png").string() + ": is a folder", 0) == 0);
    CHECK(!fs::exists(out / "s.spectrum.png"));
    CHECK(test::list_files(out).empty());
}
