#include "palette/evaluation.hpp"

#include <cmath>

namespace tessera::palette {

Evaluation evaluate(const std::vector<double>& p, const std::vector<double>& y, double baseline) {
    Evaluation e;
    e.n = static_cast<int>(y.size());
    if (e.n == 0) return e;
    double mp = 0, my = 0;
    for (int i = 0; i < e.n; ++i) {
        mp += p[i];
        my += y[i];
    }
    mp /= e.n;
    my /= e.n;
    double sxy = 0, sxx = 0, syy = 0;
    for (int i = 0; i < e.n; ++i) {
        sxy += (p[i] - mp) * (y[i] - my);
        sxx += (p[i] - mp) * (p[i] - mp);
        syy += (y[i] - my) * (y[i] - my);
        e.mae += std::fabs(p[i] - y[i]);
        e.mse += (p[i] - y[i]) * (p[i] - y[i]);
        e.baseline_mae += std::fabs(baseline - y[i]);
        e.baseline_mse += (baseline - y[i]) * (baseline - y[i]);
    }
    e.r = sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : 0.0;
    e.mae /= e.n;
    e.mse /= e.n;
    e.baseline_mae /= e.n;
    e.baseline_mse /= e.n;
    return e;
}

}  // namespace tessera::palette
