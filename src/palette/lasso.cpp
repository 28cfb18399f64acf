#include "palette/lasso.hpp"

#include <cmath>

namespace tessera::palette {

std::vector<double> lasso_lambdas(const Eigen::MatrixXd& z, const Eigen::VectorXd& y, int count, double ratio) {
    const Eigen::VectorXd r = y.array() - y.mean();
    const double lmax = (z.transpose() * r).cwiseAbs().maxCoeff() / z.rows();
    std::vector<double> l(count);
    for (int i = 0; i < count; ++i) l[i] = lmax * std::pow(ratio, double(i) / (count - 1));
    return l;
}

std::vector<LinearModel> lasso_path(const Eigen::MatrixXd& z, const Eigen::VectorXd& y,
                                    const std::vector<double>& lambdas) {
    const Eigen::Index n = z.rows(), p = z.cols();
    // Columns are standardised on the full training set but not on every fold: centre here.
    const Eigen::RowVectorXd zmean = z.colwise().mean();
    const Eigen::MatrixXd zc = z.rowwise() - zmean;
    const double ymean = y.mean();
    // Covariance updates: with the Gram matrix, a coordinate step costs O(p), not O(n).
    const Eigen::MatrixXd gram = zc.transpose() * zc / double(n);
    Eigen::VectorXd grad = zc.transpose() * (y.array() - ymean).matrix() / double(n);  // Z'r / n
    Eigen::VectorXd w = Eigen::VectorXd::Zero(p);
    std::vector<LinearModel> path;
    for (const double lambda : lambdas) {
        // Converged when no coefficient moves a prediction by more than 1e-6 rating units; near
        // duplicate features can make the tail of the path slow, hence the cap.
        for (int sweep = 0; sweep < 2000; ++sweep) {
            double max_change = 0;
            for (Eigen::Index j = 0; j < p; ++j) {
                const double cj = gram(j, j);
                if (cj <= 0) continue;
                const double rho = grad[j] + cj * w[j];
                const double wj = (rho > lambda ? rho - lambda : (rho < -lambda ? rho + lambda : 0.0)) / cj;
                const double d = wj - w[j];
                if (d != 0) {
                    grad.noalias() -= d * gram.col(j);
                    w[j] = wj;
                    max_change = std::max(max_change, std::fabs(d) * std::sqrt(cj));
                }
            }
            if (max_change < 1e-6) break;
        }
        LinearModel m;
        m.w = w;
        m.b = ymean - zmean.dot(w);
        path.push_back(m);
    }
    return path;
}

}  // namespace tessera::palette
