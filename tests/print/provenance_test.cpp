// print::Provenance: the one line, the tEXt fields and the reports' JSON object carry the same values.
#include <catch2/catch.hpp>

#include "core/json.hpp"
#include "print/provenance.hpp"

using namespace tessera;

TEST_CASE("a provenance record is one line, key/value fields and a report's JSON object alike", "[print][provenance]") {
    const print::Provenance p{"garden \"2\".toml", "tile/garden", 18446744073709551615ull / 2, "00ff00ff00ff00ff"};
    CHECK(p.text() == "Tessera " TESSERA_VERSION "; job garden \"2\".toml; section tile/garden; seed 9223372036854775807; "
                      "hash 00ff00ff00ff00ff");
    CHECK(p.fields().front() == std::pair<std::string, std::string>{"Software", "Tessera " TESSERA_VERSION});
    JsonWriter w(1);  // nested, it stays on one line
    w.begin_object().key("name").string("garden").key("provenance");
    print::provenance_json(w, p).end_object();
    CHECK(w.str() == "{\n  \"name\": \"garden\",\n  \"provenance\": {\"software\": \"Tessera " TESSERA_VERSION "\", "
                     "\"job\": \"garden \\\"2\\\".toml\", \"section\": \"tile/garden\", \"seed\": 9223372036854775807, "
                     "\"hash\": \"00ff00ff00ff00ff\"}\n}");
}
