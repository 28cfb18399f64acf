#include <catch2/catch.hpp>

#include <cmath>

#include "core/error.hpp"
#include "sampler/r_matrix.hpp"

using namespace tessera::sampler;

static double round1(double v) { return std::round(v * 10) / 10; }

TEST_CASE("BuildRMatrix reproduces the worked example of eq. 3.1", "[sampler][rmatrix]") {
    const RMatrix m = build_r_matrix({40, 20, 10});
    const double expected[3][3] = {{40.0, 17.9, 8.7}, {17.9, 20.0, 8.7}, {8.7, 8.7, 10.0}};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) CHECK(round1(m.r[i][j]) == Approx(expected[i][j]));
    // The exact values behind the rounded ones: 1 / sqrt(D) with D the accumulated density.
    CHECK(m.r[0][1] == Approx(1 / std::sqrt(1 / 1600.0 + 1 / 400.0)));
    CHECK(m.r[0][2] == Approx(1 / std::sqrt(1 / 1600.0 + 1 / 400.0 + 1 / 100.0)));
}

TEST_CASE("r^scale of the worked example (eq. 3.2) is r / min(r)", "[sampler][rmatrix]") {
    const RMatrix m = build_r_matrix({40, 20, 10});
    // eq. 3.2 prints 1.2 for entry (2, 2), but 10 / 8.7287 = 1.1456, which rounds to 1.1:
    // the printed value is a typo, so we test the true quotient.
    const double expected[3][3] = {{4.6, 2.0, 1.0}, {2.0, 2.3, 1.0}, {1.0, 1.0, 1.1}};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) CHECK(round1(m.scale[i][j]) == Approx(expected[i][j]));
    CHECK(m.scale[2][2] == Approx(1.1456).epsilon(1e-4));
    CHECK(m.scale[0][2] == 1.0);
}

TEST_CASE("classes with equal r form one priority group", "[sampler][rmatrix]") {
    // Three equal classes: every off-diagonal entry is r / sqrt(3) (all densities added at once).
    const RMatrix m = build_r_matrix({2, 2, 2});
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) CHECK(m.r[i][j] == Approx(i == j ? 2.0 : 2 / std::sqrt(3.0)));
    CHECK(m.scale[0][0] == Approx(std::sqrt(3.0)));
    // Group order does not depend on class order: the matrix permutes with the classes.
    const RMatrix a = build_r_matrix({10, 40, 20}), b = build_r_matrix({40, 20, 10});
    CHECK(a.r[1][2] == Approx(b.r[0][1]));
    CHECK(a.r[0][1] == Approx(b.r[2][0]));
    CHECK(a.r == std::vector<std::vector<double>>{a.r[0], a.r[1], a.r[2]});
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) CHECK(a.r[i][j] == a.r[j][i]);
}

TEST_CASE("r_i follow the ratios so that fill rates are proportional to them", "[sampler][rmatrix]") {
    std::vector<ClassParams> classes(3);
    classes[0].ratio = 1, classes[1].ratio = 4, classes[2].ratio = 9;
    const auto r = r_diag_from_ratios(classes);
    // eq. 3.8: N_i ~ 1 / r_i^2 must be ~ ratio_i.
    for (int i = 0; i < 3; ++i) CHECK(1 / (r[i] * r[i]) == Approx(classes[i].ratio));
    classes[1].ratio = 0;
    CHECK_THROWS_AS(r_diag_from_ratios(classes), tessera::Error);
    CHECK_THROWS_AS(build_r_matrix({}), tessera::Error);
    CHECK_THROWS_AS(build_r_matrix({1, -1}), tessera::Error);
}
