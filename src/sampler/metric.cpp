// thesis §3.3.2, eq. 3.4–3.7 (anisotropic multi-class distance). Differs from the thesis
// in the scale of the metric ellipse (see metric.hpp).
#include "sampler/metric.hpp"

#include <algorithm>
#include <cmath>

#include "sampler/proxy_kernels.hpp"

namespace tessera::sampler {

double class_separation_unit(const std::vector<ClassParams>& classes) {
    double total = 0, area = 0;
    for (const auto& c : classes) total += c.ratio;
    for (const auto& c : classes) area += c.ratio / total * M_PI * (c.spacing * c.a) * (c.spacing * c.b);
    return std::sqrt(area);
}

Vec2 metric_axes(int i, int j, const RMatrix& rm, const std::vector<ClassParams>& classes) {
    const auto& ci = classes.at(i);
    const auto& cj = classes.at(j);
    const double sa = ci.spacing * ci.a + cj.spacing * cj.a, sb = ci.spacing * ci.b + cj.spacing * cj.b;
    const double m = std::max(1.0, rm.scale.at(i).at(j) * class_separation_unit(classes) / std::sqrt(sa * sb));
    return {m * sa, m * sb};
}

double distance(const Sample& p, const Sample& q, const RMatrix& rm, const std::vector<ClassParams>& classes,
                Vec2 offset) {
    const Vec2 ax = metric_axes(p.cls, q.cls, rm, classes);
    const double d2 = kernel::metric_d2(q.p.x + offset.x - p.p.x, q.p.y + offset.y - p.p.y, std::cos(p.angle_rad),
                                        std::sin(p.angle_rad), 1 / (ax.x * ax.x), 1 / (ax.y * ax.y));
    return std::sqrt(d2);
}

bool metric_conflict(const Sample& p, const Sample& q, const RMatrix& rm, const std::vector<ClassParams>& classes,
                     Vec2 offset) {
    return distance(p, q, rm, classes, offset) < 1 ||
           distance(q, p, rm, classes, {-offset.x, -offset.y}) < 1;
}

}  // namespace tessera::sampler
