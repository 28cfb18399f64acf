#include <catch2/catch.hpp>

#include "core/error.hpp"

using tessera::Error;

TEST_CASE("errors format their file position as FILE:LINE:COL", "[core][error]") {
    CHECK(Error("bad", {"job.toml", 3, 7}).formatted() == "job.toml:3:7: bad");
    CHECK(Error("bad", {"job.toml", 3, 0}).formatted() == "job.toml:3: bad");
    CHECK(Error("bad", {"a.png"}).formatted() == "a.png: bad");
    CHECK(Error("bad").formatted() == "bad");
    CHECK(Error("bad", {"x", 1, 2}).message() == "bad");
    CHECK(Error("line one\nline two\n", {"f", 2, 1}).formatted() == "f:2:1: line one line two");
}
