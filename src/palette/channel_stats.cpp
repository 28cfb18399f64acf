#include "palette/channel_stats.hpp"

#include <cmath>

#include "palette/palette.hpp"

namespace tessera::palette {

void channel_stats(const Point3* points, int n, double* out) {
    for (int d = 0; d < 3; ++d) {
        double s[kMaxPaletteSize];  // the channel, sorted by insertion (n <= 12)
        double sum = 0;
        for (int i = 0; i < n; ++i) {
            const double v = points[i][d];
            sum += v;
            int j = i;
            for (; j > 0 && s[j - 1] > v; --j) s[j] = s[j - 1];
            s[j] = v;
        }
        const double mean = sum / n;
        double ss = 0;
        for (int i = 0; i < n; ++i) ss += (s[i] - mean) * (s[i] - mean);
        out[0 * 3 + d] = mean;
        out[1 * 3 + d] = n > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
        out[2 * 3 + d] = n % 2 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
        out[3 * 3 + d] = s[n - 1];
        out[4 * 3 + d] = s[0];
        out[5 * 3 + d] = s[n - 1] - s[0];
    }
}

}  // namespace tessera::palette
