// The runner: several job files, a summary (text and JSON), dry runs, the manifest that skips
// unchanged complete sections (and --force), the output folder's lock and its checks before work.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include "support.hpp"

namespace fs = std::filesystem;

namespace {

std::string leaf() { return (test::shared_dir() / "elements/twemoji/leaf.svg").string(); }

std::string tile_job(const std::string& name, int seed, const std::string& output_dir = "out") {
    return "version = 1\noutput_dir = \"" + output_dir + "\"\nseed = " + std::to_string(seed) + "\n\n[[tile]]\nname = \"" + name +
           "\"\nsize_mm = [40, 30]\ndpi = 72\nformats = [\"png\", \"svg\"]\nexport_samples = true\n\n[[tile.class]]\nelement = \"" +
           leaf() + "\"\nsize_mm = 6\n";
}

std::string quote(const fs::path& p) { return "'" + p.string() + "'"; }

}  // namespace

TEST_CASE("run takes several job files, reports the files written and skips unchanged sections", "[job][runner]") {
    test::TempDir dir;
    test::write_file(dir.path / "a.toml", tile_job("a", 1));
    test::write_file(dir.path / "b.toml", tile_job("b", 2));
    const std::string jobs = quote(dir.path / "a.toml") + " " + quote(dir.path / "b.toml");

    const auto dry = test::tessera("run " + jobs + " --dry-run");
    INFO(dry.err);
    REQUIRE(dry.exit_code == 0);
    CHECK(dry.out.find("tile/a: would write") != std::string::npos);
    CHECK(dry.out.find((dir.path / "out" / "b.samples.csv").string()) != std::string::npos);
    CHECK(!fs::exists(dir.path / "out"));  // a dry run writes nothing, not even the folder

    const auto first = test::tessera("run " + jobs + " --json --quiet");
    INFO(first.err);
    REQUIRE(first.exit_code == 0);
    CHECK(test::list_files(dir.path / "out") == std::vector<std::string>{"a-preview.png", "a.png", "a.samples.csv", "a.svg", "b-preview.png", "b.png", "b.samples.csv", "b.svg"});
    for (const auto& f : test::list_files(dir.path / "out"))  // the summary names every file
        CHECK(first.out.find((dir.path / "out" / f).string()) != std::string::npos);
    CHECK(first.out.find("\"section\": \"tile/a\", \"status\": \"written\"") != std::string::npos);
    const auto png_size = std::to_string(fs::file_size(dir.path / "out/b.png"));
    CHECK(first.out.find("b.png\", \"bytes\": " + png_size + "}") != std::string::npos);
    CHECK(std::count(first.out.begin(), first.out.end(), '\n') == 1);  // one JSON object
    const std::string a_png = test::read_file(dir.path / "out/a.png");

    const auto again = test::tessera("run " + jobs);
    REQUIRE(again.exit_code == 0);
    CHECK(again.out.find("tile/a: skipped") != std::string::npos);
    CHECK(again.out.find("tile/b: skipped") != std::string::npos);
    CHECK(test::tessera("run " + jobs + " --dry-run").out.find("tile/a: up to date") != std::string::npos);

    // A changed job redoes its own section only; a missing output redoes its section.
    test::write_file(dir.path / "b.toml", tile_job("b", 3));
    fs::remove(dir.path / "out/a.svg");
    const auto changed = test::tessera("run " + jobs);
    CHECK(changed.out.find("tile/a: written") != std::string::npos);
    CHECK(changed.out.find("tile/b: written") != std::string::npos);
    CHECK(test::read_file(dir.path / "out/a.png") == a_png);
    const auto forced = test::tessera("run " + jobs + " --force");
    CHECK(forced.out.find("tile/a: written") != std::string::npos);
    CHECK(test::read_file(dir.path / "out/a.png") == a_png);

    // An input's contents count, not only the job text.
    fs::copy_file(leaf(), dir.path / "own.svg");
    std::string own = tile_job("a", 1);
    own.replace(own.find(leaf()), leaf().size(), "own.svg");
    test::write_file(dir.path / "a.toml", own);
    REQUIRE(test::tessera("run " + jobs).exit_code == 0);
    CHECK(test::tessera("run " + jobs).out.find("tile/a: skipped") != std::string::npos);
    test::write_file(dir.path / "own.svg", test::read_file(dir.path / "own.svg") + "\n<!-- changed -->\n");
    CHECK(test::tessera("run " + jobs).out.find("tile/a: written") != std::string::npos);
}

TEST_CASE("all job files are validated before the first output", "[job][runner]") {
    test::TempDir dir;
    test::write_file(dir.path / "a.toml", tile_job("a", 1));
    test::write_file(dir.path / "b.toml", tile_job("b", 1) + "bogus = 1\n");
    const auto r = test::tessera("run " + quote(dir.path / "a.toml") + " " + quote(dir.path / "b.toml"));
    CHECK(r.exit_code == 2);
    CHECK(r.err.rfind((dir.path / "b.toml").string() + ":", 0) == 0);
    CHECK(!fs::exists(dir.path / "out"));
    // Two job files writing one file collide before any work.
    test::write_file(dir.path / "b.toml", tile_job("a", 2));
    const auto both = test::tessera("run " + quote(dir.path / "a.toml") + " " + quote(dir.path / "b.toml"));
    CHECK(both.exit_code == 2);
    CHECK(both.err.find("written by another section") != std::string::npos);
    CHECK(!fs::exists(dir.path / "out"));
}

TEST_CASE("several sections at once (--jobs) give the same bytes as one at a time", "[job][runner]") {
    test::TempDir dir;
    std::string jobs;
    for (int i = 0; i < 4; ++i) {
        test::write_file(dir.path / ("j" + std::to_string(i) + ".toml"), tile_job("t" + std::to_string(i), i + 1));
        jobs += " " + quote(dir.path / ("j" + std::to_string(i) + ".toml"));
    }
    REQUIRE(test::tessera("run" + jobs + " --jobs 1 -q --out " + quote(dir.path / "one")).exit_code == 0);
    REQUIRE(test::tessera("run" + jobs + " --jobs 3 -q --out " + quote(dir.path / "three")).exit_code == 0);
    const auto files = test::list_files(dir.path / "one");
    CHECK(files.size() == 16);  // 4 tiles x (2 formats, the preview, the samples)
    CHECK(files == test::list_files(dir.path / "three"));
    for (const auto& f : files) CHECK(test::read_file(dir.path / "one" / f) == test::read_file(dir.path / "three" / f));
}

TEST_CASE("a locked output folder refuses a second run, naming the holder", "[job][runner]") {
    test::TempDir dir;
    test::write_file(dir.path / "a.toml", tile_job("a", 1));
    fs::create_directories(dir.path / "out/.tessera");
    const int fd = ::open((dir.path / "out/.tessera/lock").c_str(), O_RDWR | O_CREAT, 0644);
    REQUIRE(fd >= 0);
    REQUIRE(::flock(fd, LOCK_EX) == 0);
    REQUIRE(::write(fd, "4242\n", 5) == 5);
    const auto r = test::tessera("run " + quote(dir.path / "a.toml") + " -q");
    ::close(fd);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("in use by another tessera run (pid 4242)") != std::string::npos);
    CHECK(test::list_files(dir.path / "out").empty());
    CHECK(test::tessera("run " + quote(dir.path / "a.toml") + " -q").exit_code == 0);  // released
}

TEST_CASE("output folders that cannot take the outputs are refused before work", "[job][runner]") {
    test::TempDir dir;
    test::write_file(dir.path / "a.toml", tile_job("a", 1));
    const std::string job = quote(dir.path / "a.toml");
    test::write_file(dir.path / "out", "a file, not a folder");
    auto r = test::tessera("run " + job + " -q");
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("is not a folder") != std::string::npos);
    fs::remove(dir.path / "out");

    fs::create_directories(dir.path / "out/a.png");  // an output name taken by a folder
    r = test::tessera("run " + job + " -q");
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("a.png is a folder") != std::string::npos);
    CHECK(test::list_files(dir.path / "out").empty());  // checked before work: no a.svg either
    fs::remove(dir.path / "out/a.png");

    if (::geteuid() != 0) {  // root writes into read-only folders anyway
        fs::permissions(dir.path / "out", fs::perms::owner_read | fs::perms::owner_exec);
        r = test::tessera("run " + job + " -q");
        fs::permissions(dir.path / "out", fs::perms::owner_all);
        CHECK(r.exit_code == 2);
        CHECK(r.err.find("not writable") != std::string::npos);
    }
}

TEST_CASE("a symlink at an output path is replaced, never followed", "[job][runner]") {
    test::TempDir dir;
    test::write_file(dir.path / "a.toml", tile_job("a", 1));
    test::write_file(dir.path / "victim.txt", "keep me");
    fs::create_directories(dir.path / "out");
    fs::create_symlink(dir.path / "victim.txt", dir.path / "out/a.png");
    // A planted symlink at a predictable temporary name is not written through either.
    REQUIRE(test::tessera("run " + quote(dir.path / "a.toml") + " -q").exit_code == 0);
    CHECK(test::read_file(dir.path / "victim.txt") == "keep me");
    CHECK(fs::is_regular_file(fs::symlink_status(dir.path / "out/a.png")));
    CHECK(test::read_file(dir.path / "out/a.png").rfind("\x89PNG", 0) == 0);
}

TEST_CASE("two runs into two folders leave every file the same, the run's own record (.tessera) included", "[job][runner]") {
    test::TempDir dir;
    test::write_file(dir.path / "a.toml", tile_job("a", 1));
    for (const char* out : {"one", "two"})
        REQUIRE(test::tessera("run " + quote(dir.path / "a.toml") + " --quiet --out " + quote(dir.path / out)).exit_code == 0);
    // A batch task's section lock too: it names its holder only while held.
    REQUIRE(test::tessera("run " + quote(dir.path / "a.toml") + " --quiet --section a --out " + quote(dir.path / "two")).exit_code == 0);
    std::vector<std::string> files;
    for (const auto& e : fs::recursive_directory_iterator(dir.path / "one"))
        if (e.is_regular_file()) files.push_back(fs::relative(e.path(), dir.path / "one").string());
    CHECK(std::count(files.begin(), files.end(), ".tessera/lock") == 1);
    for (const auto& f : files) {
        INFO(f);
        CHECK(test::read_file(dir.path / "one" / f) == test::read_file(dir.path / "two" / f));
    }
    CHECK(test::read_file(dir.path / "two/.tessera/sections/a.lock").empty());
}
