#include <catch2/catch.hpp>

#include <cmath>

#include "palette/evaluation.hpp"
#include "palette/lasso.hpp"
#include "palette/mlp.hpp"
#include "palette/standardizer.hpp"

using namespace tessera;
using namespace tessera::palette;

namespace {

// y = 2 x0 - x3 + noise, 10 features of which 8 are irrelevant.
void synthetic(int n, Eigen::MatrixXd& x, Eigen::VectorXd& y) {
    Rng rng(7);
    x.resize(n, 10);
    y.resize(n);
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < 10; ++j) x(i, j) = rng.normal();
        y[i] = 3 + 2 * x(i, 0) - x(i, 3) + 0.1 * rng.normal();
    }
}

}  // namespace

TEST_CASE("LASSO: large lambda keeps only the real effects, small lambda recovers them", "[palette][learners]") {
    Eigen::MatrixXd x;
    Eigen::VectorXd y;
    synthetic(400, x, y);
    const Eigen::MatrixXd z = Standardizer::fit(x).apply(x);
    const auto lambdas = lasso_lambdas(z, y, 20, 1e-4);
    const auto path = lasso_path(z, y, lambdas);
    CHECK(path.front().w.cwiseAbs().maxCoeff() < 1e-9);  // lambda_max: all zero
    const auto& mid = path[6];                            // lambda ~ 0.1 lambda_max
    CHECK(std::fabs(mid.w[0]) > 0.5);
    CHECK(std::fabs(mid.w[3]) > 0.2);
    for (int j : {1, 2, 4, 5, 6, 7, 8, 9}) CHECK(mid.w[j] == 0);
    const auto& last = path.back();
    CHECK(last.w[0] == Approx(2 * std::sqrt((x.col(0).array() - x.col(0).mean()).square().sum() / 399)).epsilon(0.02));
    Eigen::VectorXd zr = z.row(0).transpose();
    CHECK(last.predict(zr.data()) == Approx(y[0]).margin(0.4));
}

TEST_CASE("MLP: learns a nonlinear function; a merged ensemble equals the mean of its nets", "[palette][learners]") {
    Rng data(3);
    const int n = 600;
    Eigen::MatrixXd z(n, 4);
    Eigen::VectorXd y(n);
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < 4; ++j) z(i, j) = data.normal();
        y[i] = std::sin(z(i, 0)) + z(i, 1) * z(i, 1) * 0.5;
    }
    MlpOptions opt;
    opt.hidden = 16;
    opt.epochs = 60;
    opt.weight_decay = 1e-4;
    std::vector<Mlp> nets;
    for (int k = 0; k < 3; ++k) {
        Rng rng(100 + k);
        nets.push_back(train_mlp(z, y, opt, rng));
    }
    const Mlp merged = merge_ensemble(nets);
    CHECK(merged.b1.size() == 48);
    std::vector<double> pred, actual;
    for (int i = 0; i < n; ++i) {
        const Eigen::VectorXf row = z.row(i).transpose().cast<float>();
        double mean = 0;
        for (const auto& net : nets) mean += net.predict(row.data()) / 3;
        REQUIRE(merged.predict(row.data()) == Approx(mean).margin(1e-5));
        pred.push_back(mean);
        actual.push_back(y[i]);
    }
    CHECK(evaluate(pred, actual, 0).r > 0.9);
}

TEST_CASE("evaluate: Pearson r, MAE, MSE and the constant baseline", "[palette][learners]") {
    const Evaluation e = evaluate({1, 2, 3, 4}, {2, 4, 6, 8}, 5);
    CHECK(e.n == 4);
    CHECK(e.r == Approx(1));
    CHECK(e.mae == Approx(2.5));
    CHECK(e.mse == Approx((1 + 4 + 9 + 16) / 4.0));
    CHECK(e.baseline_mae == Approx((3 + 1 + 1 + 3) / 4.0));
    CHECK(e.baseline_mse == Approx((9 + 1 + 1 + 9) / 4.0));
    CHECK(evaluate({3, 3, 3}, {1, 2, 3}, 2).r == 0);
}
