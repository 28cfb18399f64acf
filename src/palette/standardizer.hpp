// Per-feature standardisation (zero mean, unit variance on the training set). Constant
// features get scale 1 so that they map to 0 and never divide by zero.
#pragma once
#include <Eigen/Core>
#include <vector>

namespace tessera::palette {

struct Standardizer {
    std::vector<double> mean, scale;
    std::vector<double> inv_scale;  // 1 / scale, so that rating multiplies (set by fit and set_inverse)

    void set_inverse();

    static Standardizer fit(const Eigen::MatrixXd& x);
    Eigen::MatrixXd apply(const Eigen::MatrixXd& x) const;
    // In place on one row of raw features.
    void apply(double* row) const {
        for (size_t j = 0; j < mean.size(); ++j) row[j] = (row[j] - mean[j]) * inv_scale[j];
    }
};

}  // namespace tessera::palette
