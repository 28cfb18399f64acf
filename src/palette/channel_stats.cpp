#include "palette/channel_stats.hpp"

#include <algorithm>
#include <cmath>

#include "palette/palette.hpp"

namespace tessera::palette {

double median_of(const double* v, int n) {
    double s[kMaxPaletteSize];
    for (int i = 0; i < n; ++i) {  // insertion sort: n <= 12
        int j = i;
        for (; j > 0 && s[j - 1] > v[i]; --j) s[j] = s[j - 1];
        s[j] = v[i];
    }
    return n % 2 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
}

void channel_stats(const Point3* points, int n, double* out) {
    for (int d = 0; d < 3; ++d) {
        double v[kMaxPaletteSize];
        double sum = 0, mx = points[0][d], mn = points[0][d];
        for (int i = 0; i < n; ++i) {
            v[i] = points[i][d];
            sum += v[i];
            mx = std::max(mx, v[i]);
            mn = std::min(mn, v[i]);
        }
        const double mean = sum / n;
        double ss = 0;
        for (int i = 0; i < n; ++i) ss += (v[i] - mean) * (v[i] - mean);
        out[0 * 3 + d] = mean;
        out[1 * 3 + d] = n > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
        out[2 * 3 + d] = median_of(v, n);
        out[3 * 3 + d] = mx;
        out[4 * 3 + d] = mn;
        out[5 * 3 + d] = mx - mn;
    }
}

}  // namespace tessera::palette
