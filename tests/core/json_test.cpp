#include <catch2/catch.hpp>

#include <cmath>

#include "core/json.hpp"

using namespace tessera;

TEST_CASE("JSON numbers keep their digits and turn non-finite values into null", "[core][json]") {
    CHECK(json_number(0.1234567891234) == "0.123456789");
    CHECK(json_number(0.1234567891234, 6) == "0.123457");
    CHECK(json_number(-3) == "-3");
    CHECK(json_number(NAN) == "null");
    CHECK(json_number(INFINITY) == "null");
}

TEST_CASE("JSON strings escape quotes, backslashes and control characters", "[core][json]") {
    CHECK(json_string("plain") == "\"plain\"");
    CHECK(json_string("a\"b\\c") == "\"a\\\"b\\\\c\"");
    CHECK(json_string("tab\there\n") == "\"tab\\u0009here\\u000a\"");
    CHECK(json_string("caf\xc3\xa9") == "\"caf\xc3\xa9\"");  // UTF-8 passes through
}
