#include "palette/harmony.hpp"

#include <cmath>

namespace tessera::palette {

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;

// tanh through one exp (libm's tanh is several times slower; features need ~1e-15 absolute).
double fast_tanh(double x) {
    if (x > 20) return 1;
    if (x < -20) return -1;
    const double e = std::exp(2 * x);
    return (e - 1) / (e + 1);
}
}  // namespace

double ou_luo_hue_term(double L, double C, double h_deg) {
    const double ec = 0.5 + 0.5 * fast_tanh(-2 + 0.5 * C);
    const double hs = -0.08 - 0.14 * std::sin((h_deg + 50) * kDeg) - 0.07 * std::sin((2 * h_deg + 90) * kDeg);
    const double t = (90 - h_deg) / 10;
    const double ey = (0.22 * L - 12.8) / 10 * std::exp(t - std::exp(t));
    return ec * (hs + ey);
}

double ou_luo_hue_term(const Lab& lab, double C, double h_deg) {
    if (C < 1e-9) return ou_luo_hue_term(lab.L, C, h_deg);
    const double c = lab.a / C, s = lab.b / C;
    const double ec = 0.5 + 0.5 * fast_tanh(-2 + 0.5 * C);
    // sin(h + 50) = s cos 50 + c sin 50; sin(2h + 90) = cos 2h = c^2 - s^2.
    const double hs = -0.08 - 0.14 * (s * 0.64278760968653936 + c * 0.76604444311897801) - 0.07 * (c * c - s * s);
    const double t = (90 - h_deg) / 10;
    const double ey = (0.22 * lab.L - 12.8) / 10 * std::exp(t - std::exp(t));
    return ec * (hs + ey);
}

double ou_luo_harmony(const Lab& x, double c1, double hsy_x, const Lab& y, double c2, double hsy_y) {
    const double dCab = c1 - c2;
    // CIELAB hue difference: dH^2 = dE^2 - dL^2 - dC^2 = 2 (C1 C2 - a1 a2 - b1 b2).
    const double dH2 = std::max(0.0, 2 * (c1 * c2 - x.a * y.a - x.b * y.b));
    const double dC = std::sqrt(dH2 + (dCab / 1.46) * (dCab / 1.46));
    const double hc = 0.04 + 0.53 * fast_tanh(0.8 - 0.045 * dC);
    const double hl_sum = 0.28 + 0.54 * fast_tanh(-3.88 + 0.029 * (x.L + y.L));
    const double hl_diff = 0.14 + 0.15 * fast_tanh(-2 + 0.2 * std::fabs(x.L - y.L));
    return hc + hl_sum + hl_diff + hsy_x + hsy_y;
}

double ou_luo_harmony(const Lab& x, const Lab& y) {
    const Lch a = lab_to_lch(x), b = lab_to_lch(y);
    return ou_luo_harmony(x, a.C, ou_luo_hue_term(a.L, a.C, a.h), y, b.C, ou_luo_hue_term(b.L, b.C, b.h));
}

}  // namespace tessera::palette
