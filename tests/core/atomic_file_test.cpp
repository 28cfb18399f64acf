#include <catch2/catch.hpp>

#include "core/atomic_file.hpp"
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
