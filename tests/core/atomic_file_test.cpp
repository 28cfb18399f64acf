#include <catch2/catch.hpp>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "support.hpp"

using namespace tessera;

TEST_CASE("atomic writes replace the target whole and leave no temporary", "[core][atomic]") {
    test::TempDir dir;
    const auto target = dir.path / "sub" / "file.txt";
    write_file_atomic(target, "first");
    write_file_atomic(target, "second");
    CHECK(test::read_file(target) == "second");
    CHECK(test::list_files(dir.path) == std::vector<std::string>{"sub/file.txt"});
}

TEST_CASE("an uncommitted atomic output leaves the old file untouched", "[core][atomic]") {
    test::TempDir dir;
    const auto target = dir.path / "out.pdf";
    test::write_file(target, "good");
    {
        AtomicOutput out(target);
        test::write_file(out.temp(), "half-writ");
    }  // destroyed without commit, as when an exception unwinds
    CHECK(test::read_file(target) == "good");
    CHECK(test::list_files(dir.path) == std::vector<std::string>{"out.pdf"});
}

TEST_CASE("an output set replaces its files together, or none of them", "[core][atomic]") {
    test::TempDir dir;
    const auto a = dir.path / "a.txt", b = dir.path / "b.txt", other = dir.path / "other.txt";
    write_file_atomic(a, "old a");
    write_file_atomic(b, "old b");
    try {
        OutputSet set({a, b});
        write_file_atomic(a, "new a");
        write_file_atomic(other, "not in the set");  // committed at once
        CHECK(test::read_file(a) == "old a");        // staged until the set commits
        throw std::runtime_error("disk full while writing b");
    } catch (const std::runtime_error&) {
    }
    CHECK(test::read_file(a) == "old a");
    CHECK(test::read_file(b) == "old b");
    CHECK(test::read_file(other) == "not in the set");
    CHECK(test::list_files(dir.path) == std::vector<std::string>{"a.txt", "b.txt", "other.txt"});
    {
        OutputSet set({a, b});
        write_file_atomic(a, "new a");
        write_file_atomic(b, "new b");
        CHECK(test::read_file(b) == "old b");
        set.commit();
    }
    CHECK(test::read_file(a) == "new a");
    CHECK(test::read_file(b) == "new b");
    CHECK(test::list_files(dir.path) == std::vector<std::string>{"a.txt", "b.txt", "other.txt"});
}

TEST_CASE("temporaries of a killed writer are recognised; other files are kept", "[core][atomic]") {
    test::TempDir dir;
    test::write_file(dir.path / "a.pdf.tessera-tmp-99999-0", "half");
    test::write_file(dir.path / "keep.tmp-123", "not ours");
    test::write_file(dir.path / "a.pdf", "whole");
    std::filesystem::create_symlink(dir.path / "a.pdf", dir.path / "b.pdf.tessera-tmp-1-1");  // a symlink is not ours either
    CHECK(remove_stale_temporaries(dir.path) == 1);
    CHECK(!std::filesystem::exists(dir.path / "a.pdf.tessera-tmp-99999-0"));
    CHECK(std::filesystem::is_symlink(dir.path / "b.pdf.tessera-tmp-1-1"));
    CHECK(test::read_file(dir.path / "keep.tmp-123") == "not ours");
    CHECK(test::read_file(dir.path / "a.pdf") == "whole");
}

TEST_CASE("temporaries of named files only are removed when names are given", "[core][atomic]") {
    test::TempDir dir;
    test::write_file(dir.path / "a.pdf.tessera-tmp-99999-0", "half of a");
    test::write_file(dir.path / "a.png.tessera-tmp-99999-1", "half of a's png");
    test::write_file(dir.path / "b.pdf.tessera-tmp-4242-0", "another task's, still writing");
    CHECK(remove_stale_temporaries(dir.path, {"a.pdf", "a.png", "c.svg"}) == 2);
    CHECK(test::list_files(dir.path) == std::vector<std::string>{"b.pdf.tessera-tmp-4242-0"});
}

TEST_CASE("a folder at the target, or a file where its folder goes, is bad input and nothing is written", "[core][atomic]") {
    test::TempDir dir;
    std::filesystem::create_directories(dir.path / "folder");
    test::write_file(dir.path / "file", "x");
    const auto before = test::list_files(dir.path);
    for (const auto& [target, named] : {std::pair{dir.path / "folder", dir.path / "folder"},
                                        std::pair{dir.path / "file" / "a.png", dir.path / "file"},
                                        std::pair{dir.path / "file" / "deeper" / "a.png", dir.path / "file"}}) {
        INFO(target);
        try {
            write_file_atomic(target, "bytes");
            FAIL("written");
        } catch (const Error& e) {
            CHECK(e.pos().file == named.string());
        }
    }
    CHECK(test::list_files(dir.path) == before);
}
