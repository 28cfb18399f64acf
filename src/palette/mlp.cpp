#include "palette/mlp.hpp"

#include <cmath>
#include <numeric>
#include <vector>

namespace tessera::palette {

double Mlp::predict(const float* z) const {
    const int h = static_cast<int>(b1.size()), p = static_cast<int>(w1.cols());
    Eigen::Map<const Eigen::VectorXf> x(z, p);
    Eigen::Matrix<float, Eigen::Dynamic, 1, 0, kMaxHidden, 1> a(h);
    a.noalias() = w1 * x;
    a += b1;
    // Eigen's vectorised tanh, the same function training used.
    a = a.array().tanh();
    return b2 + a.dot(w2);
}

Mlp merge_ensemble(const std::vector<Mlp>& nets) {
    int hidden = 0;
    for (const auto& n : nets) hidden += static_cast<int>(n.b1.size());
    Mlp m;
    m.w1.resize(hidden, nets.front().w1.cols());
    m.b1.resize(hidden);
    m.w2.resize(hidden);
    m.b2 = 0;
    const float k = static_cast<float>(nets.size());
    int row = 0;
    for (const auto& n : nets) {
        const auto h = n.b1.size();
        m.w1.middleRows(row, h) = n.w1;
        m.b1.segment(row, h) = n.b1;
        m.w2.segment(row, h) = n.w2 / k;
        m.b2 += n.b2 / k;
        row += static_cast<int>(h);
    }
    return m;
}

Mlp train_mlp(const Eigen::MatrixXd& zd, const Eigen::VectorXd& yd, const MlpOptions& opt, Rng& rng) {
    const int n = static_cast<int>(zd.rows()), p = static_cast<int>(zd.cols()), h = opt.hidden;
    const Eigen::MatrixXf z = zd.cast<float>().transpose();  // p x n: samples as columns
    const double ymean = yd.mean();
    const double ysd = std::max(1e-9, std::sqrt((yd.array() - ymean).square().mean()));
    const Eigen::VectorXf y = ((yd.array() - ymean) / ysd).cast<float>();

    Mlp m;
    m.w1.resize(h, p);
    m.b1 = Eigen::VectorXf::Zero(h);
    m.w2.resize(h);
    const double s1 = 1.0 / std::sqrt(double(p)), s2 = 1.0 / std::sqrt(double(h));
    for (int i = 0; i < h; ++i)
        for (int j = 0; j < p; ++j) m.w1(i, j) = static_cast<float>(rng.normal() * s1);
    for (int i = 0; i < h; ++i) m.w2[i] = static_cast<float>(rng.normal() * s2);
    m.b2 = 0;

    // Adam state.
    Eigen::MatrixXf mw1 = Eigen::MatrixXf::Zero(h, p), vw1 = mw1;
    Eigen::VectorXf mb1 = Eigen::VectorXf::Zero(h), vb1 = mb1, mw2 = mb1, vw2 = mb1;
    float mb2 = 0, vb2 = 0;
    const float beta1 = 0.9f, beta2 = 0.999f, eps = 1e-8f;
    const float wd = static_cast<float>(opt.weight_decay);
    const int steps_per_epoch = n / opt.batch, total_steps = std::max(1, steps_per_epoch * opt.epochs);
    int t = 0;

    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    Eigen::MatrixXf xb(p, opt.batch), a(h, opt.batch), gw1(h, p), da(h, opt.batch);
    Eigen::VectorXf yb(opt.batch), out(opt.batch), gb1(h), gw2(h);
    for (int epoch = 0; epoch < opt.epochs; ++epoch) {
        for (int i = n - 1; i > 0; --i) std::swap(order[i], order[rng.below(i + 1)]);
        for (int start = 0; start + opt.batch <= n; start += opt.batch) {
            const int bs = opt.batch;
            for (int k = 0; k < bs; ++k) {
                xb.col(k) = z.col(order[start + k]);
                yb[k] = y[order[start + k]];
            }
            a.noalias() = m.w1 * xb;
            a.colwise() += m.b1;
            a = a.array().tanh();
            out.noalias() = a.transpose() * m.w2;
            out.array() += m.b2;
            const Eigen::VectorXf g = (out - yb) * (2.0f / bs);  // d loss / d out
            gw2.noalias() = a * g;
            gw2 += 2 * wd * m.w2;
            const float gb2 = g.sum();
            da.noalias() = m.w2 * g.transpose();
            da.array() *= 1 - a.array().square();
            gw1.noalias() = da * xb.transpose();
            gw1 += 2 * wd * m.w1;
            gb1 = da.rowwise().sum();

            // Annealing measured +0.002 in cross-validated r over a constant rate.
            const float lr =
                static_cast<float>(opt.learning_rate * 0.5 * (1 + std::cos(3.14159265358979323846 * t / total_steps)));
            ++t;
            const float c1 = 1 - std::pow(beta1, float(t)), c2 = 1 - std::pow(beta2, float(t));
            const float step = lr * std::sqrt(c2) / c1;
            auto adam = [&](auto& param, auto& mom, auto& vel, const auto& grad) {
                mom = beta1 * mom + (1 - beta1) * grad;
                vel = beta2 * vel + (1 - beta2) * grad.cwiseProduct(grad);
                param.array() -= step * mom.array() / (vel.array().sqrt() + eps);
            };
            adam(m.w1, mw1, vw1, gw1);
            adam(m.b1, mb1, vb1, gb1);
            adam(m.w2, mw2, vw2, gw2);
            mb2 = beta1 * mb2 + (1 - beta1) * gb2;
            vb2 = beta2 * vb2 + (1 - beta2) * gb2 * gb2;
            m.b2 -= step * mb2 / (std::sqrt(vb2) + eps);
        }
    }
    // Map back to the rating scale.
    m.w2 *= static_cast<float>(ysd);
    m.b2 = static_cast<float>(m.b2 * ysd + ymean);
    return m;
}

}  // namespace tessera::palette
