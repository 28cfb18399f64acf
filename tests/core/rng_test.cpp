#include <catch2/catch.hpp>

#include <cmath>

#include "core/rng.hpp"

using tessera::Rng;

TEST_CASE("the RNG is deterministic per seed and differs between seeds", "[core][rng]") {
    Rng a(42), b(42), c(43);
    bool differs = false;
    for (int i = 0; i < 100; ++i) {
        const auto x = a.next();
        CHECK(x == b.next());
        differs |= x != c.next();
    }
    CHECK(differs);
}

TEST_CASE("uniform and below stay in range and are roughly uniform", "[core][rng]") {
    Rng r(7);
    int counts[10] = {};
    for (int i = 0; i < 100000; ++i) {
        const double u = r.uniform();
        REQUIRE(u >= 0.0);
        REQUIRE(u < 1.0);
        const auto k = r.below(10);
        REQUIRE(k < 10);
        ++counts[k];
    }
    for (int c : counts) CHECK(std::abs(c - 10000) < 500);  // > 5 sigma
}

TEST_CASE("derived streams are independent of draws from the parent", "[core][rng]") {
    Rng a(1);
    const auto first = a.derive(5).next();
    a.next();
    CHECK(a.derive(5).next() == first);
    CHECK(a.derive(6).next() != first);
}
