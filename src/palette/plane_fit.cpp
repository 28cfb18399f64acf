#include "palette/plane_fit.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace tessera::palette {

namespace {

void orient(Eigen::Vector3d& v) {
    int k = 0;
    for (int i = 1; i < 3; ++i)
        if (std::fabs(v[i]) > std::fabs(v[k]) + 1e-12) k = i;
    if (v[k] < 0) v = -v;
}

}  // namespace

void plane_features(const Point3* points, int n, double* out) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int i = 0; i < n; ++i) mean += Eigen::Vector3d(points[i][0], points[i][1], points[i][2]);
    mean /= n;
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d d = Eigen::Vector3d(points[i][0], points[i][1], points[i][2]) - mean;
        scatter.noalias() += d * d.transpose();
    }
    const double total = scatter.trace();
    Eigen::Vector3d normal(0, 0, 1);
    Eigen::Vector3d lambda = Eigen::Vector3d::Zero();  // ascending
    if (total > 1e-14) {
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
        eig.computeDirect(scatter);
        lambda = eig.eigenvalues().cwiseMax(0.0);
        if (lambda[1] > 1e-10 * total) {
            normal = eig.eigenvectors().col(0);
        } else {  // collinear: the plane is not determined by the colours
            const Eigen::Vector3d u = eig.eigenvectors().col(2);
            Eigen::Vector3d r(0, 0, 1);
            if (std::fabs(u.z()) > 0.999) r = Eigen::Vector3d(1, 0, 0);
            normal = (r - r.dot(u) * u).normalized();
        }
    }
    orient(normal);
    for (int i = 0; i < 3; ++i) out[i] = normal[i];
    const double sum = lambda.sum();
    for (int i = 0; i < 3; ++i) out[3 + i] = sum > 0 ? lambda[2 - i] / sum : 0.0;
    // Squared distances to the plane through the mean add up to the smallest eigenvalue of
    // the scatter matrix.
    double sse = 0;
    for (int i = 0; i < n; ++i) {
        const double d = normal.dot(Eigen::Vector3d(points[i][0], points[i][1], points[i][2]) - mean);
        sse += d * d;
    }
    out[6] = sse;
}

}  // namespace tessera::palette
