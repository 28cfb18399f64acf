// LASSO regression (thesis §4.2.3, eq. 4.1) by cyclic coordinate descent on standardised
// features, along a decreasing path of lambdas with warm starts (Friedman et al. 2010).
// The objective is glmnet's scaling, (1/2n) sum (w.f_i + b - r_i)^2 + lambda |w|_1, which is
// eq. 4.1 with lambda divided by 2n; lambda is chosen by k-fold cross-validation.
#pragma once
#include <Eigen/Core>
#include <vector>

namespace tessera::palette {

struct LinearModel {
    Eigen::VectorXd w;  // on standardised features
    double b = 0;
    double predict(const double* z) const {
        double s = b;
        for (Eigen::Index j = 0; j < w.size(); ++j) s += w[j] * z[j];
        return s;
    }
};

// lambda_max (the smallest lambda giving w = 0) down to lambda_max * ratio, log-spaced.
std::vector<double> lasso_lambdas(const Eigen::MatrixXd& z, const Eigen::VectorXd& y, int count = 40,
                                  double ratio = 1e-4);

// One fit per lambda (in the given, decreasing, order).
std::vector<LinearModel> lasso_path(const Eigen::MatrixXd& z, const Eigen::VectorXd& y,
                                    const std::vector<double>& lambdas);

}  // namespace tessera::palette
