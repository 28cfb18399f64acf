#include "palette/gradation.hpp"

#include "palette/palette.hpp"

namespace tessera::palette {

double gradation_r2(const double* y, int n) {
    if (n < 2) return 0.0;
    double mx = (n - 1) / 2.0, my = 0;
    for (int i = 0; i < n; ++i) my += y[i];
    my /= n;
    double sxy = 0, sxx = 0, syy = 0;
    for (int i = 0; i < n; ++i) {
        const double dx = i - mx, dy = y[i] - my;
        sxy += dx * dy;
        sxx += dx * dx;
        syy += dy * dy;
    }
    if (syy <= 1e-12 * (1 + my * my)) return 0.0;
    return sxy * sxy / (sxx * syy);
}

double hue_gradation_r2(const double* hue_deg, int n) {
    double u[kMaxPaletteSize];
    for (int i = 0; i < n; ++i) {
        if (i == 0) {
            u[0] = hue_deg[0];
            continue;
        }
        double step = hue_deg[i] - hue_deg[i - 1];
        while (step > 180) step -= 360;
        while (step < -180) step += 360;
        u[i] = u[i - 1] + step;
    }
    return gradation_r2(u, n);
}

}  // namespace tessera::palette
