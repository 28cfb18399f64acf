// The section table: every kind's sections are parsed and run in the order of the job file,
// reserved kinds are refused, and the messages list the supported kinds from the table.
#include <catch2/catch.hpp>

#include "job/job.hpp"
#include "support.hpp"

namespace {

std::string tile(const std::string& name) {
    const std::string leaf = (test::shared_dir() / "elements/twemoji/leaf.svg").string();
    return "[[tile]]\nname = \"" + name + "\"\nsize_mm = [20, 20]\ndpi = 72\nformats = [\"png\"]\n"
           "[[tile.class]]\nelement = \"" + leaf + "\"\nsize_mm = 6\n\n";
}

std::string sheet(const std::string& name) {
    const std::string camera = (test::shared_dir() / "images/camera.png").string();
    return "[[magic_sheet]]\nname = \"" + name + "\"\ncommon = \"" + camera + "\"\nshares = [\"" + camera +
           "\"]\nsecrets = [\"" + camera + "\"]\nmode = \"binary\"\noptimize = false\n\n";
}

}  // namespace

TEST_CASE("sections of different kinds keep the order of the job file", "[job][sections]") {
    test::TempDir dir;
    const auto file = dir.path / "job.toml";
    test::write_file(file, "version = 1\n\n" + sheet("m1") + tile("t1") + sheet("m2") + tile("t2"));
    const tessera::job::Job job = tessera::job::parse_job(file, {});
    REQUIRE(job.sections.size() == 4);
    CHECK(job.sections[0].outputs.front() == "m1-common.pdf");
    CHECK(job.sections[1].outputs == std::vector<std::string>{"t1.png", "t1-preview.png"});
    CHECK(job.sections[2].outputs.front() == "m2-common.pdf");
    CHECK(job.sections[3].outputs == std::vector<std::string>{"t2.png", "t2-preview.png"});
}

TEST_CASE("the first bad section in file order is the one reported", "[job][sections][errors]") {
    test::TempDir dir;
    const auto file = dir.path / "job.toml";
    // Both sections are named "x": the later one, the tile on line 11, is the duplicate.
    test::write_file(file, "version = 1\n\n" + sheet("x") + tile("x"));
    try {
        tessera::job::parse_job(file, {});
        FAIL("a duplicate name was accepted");
    } catch (const tessera::Error& e) {
        CHECK(e.pos().line == 12);
        CHECK_THAT(e.message(), Catch::Contains("used by another section"));
    }
}

TEST_CASE("missing sections are refused, naming the supported kinds", "[job][sections][errors]") {
    test::TempDir dir;
    const auto file = dir.path / "job.toml";
    test::write_file(file, "version = 1\n");
    try {
        tessera::job::parse_job(file, {});
        FAIL("a job without sections was accepted");
    } catch (const tessera::Error& e) {
        CHECK_THAT(e.message(), Catch::Contains("job has no sections: add a [[tile]] or a [[coloring]] or a [[magic_sheet]]"));
        CHECK(e.pos().line == 1);  // FILE:1:1:, as every other job error has a line and column
        CHECK(e.pos().column == 1);
    }
}
