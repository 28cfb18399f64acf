#include "job/samples_csv.hpp"

#include <cmath>
#include <cstdio>

namespace tessera::job {

std::string samples_csv(const std::vector<sampler::Sample>& samples) {
    std::string out = "x_mm,y_mm,class,angle_deg,a_mm,b_mm\n";
    char row[160];
    for (const auto& s : samples) {
        // %.17g round-trips doubles, so overlap checks on the CSV see exactly what the sampler saw.
        std::snprintf(row, sizeof row, "%.17g,%.17g,%d,%.17g,%.17g,%.17g\n", s.p.x, s.p.y, s.cls,
                      s.angle_rad * 180.0 / M_PI, s.a, s.b);
        out += row;
    }
    return out;
}

}  // namespace tessera::job
