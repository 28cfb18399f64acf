#include "palette/standardizer.hpp"

#include <cmath>

namespace tessera::palette {

Standardizer Standardizer::fit(const Eigen::MatrixXd& x) {
    Standardizer s;
    const auto n = x.rows();
    s.mean.resize(x.cols());
    s.scale.resize(x.cols());
    for (Eigen::Index j = 0; j < x.cols(); ++j) {
        const double m = x.col(j).mean();
        const double var = (x.col(j).array() - m).square().sum() / std::max<Eigen::Index>(1, n - 1);
        s.mean[j] = m;
        s.scale[j] = var > 1e-20 ? std::sqrt(var) : 1.0;
    }
    s.set_inverse();
    return s;
}

void Standardizer::set_inverse() {
    inv_scale.resize(scale.size());
    for (size_t j = 0; j < scale.size(); ++j) inv_scale[j] = 1.0 / scale[j];
}

Eigen::MatrixXd Standardizer::apply(const Eigen::MatrixXd& x) const {
    Eigen::MatrixXd z(x.rows(), x.cols());
    for (Eigen::Index j = 0; j < x.cols(); ++j) z.col(j) = (x.col(j).array() - mean[j]) * inv_scale[j];
    return z;
}

}  // namespace tessera::palette
