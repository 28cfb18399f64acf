// thesis §3.3.2, eq. 3.4–3.7: the anisotropic multi-class distance between samples and
// the symmetric conflict rule built on it.
#pragma once
#include <vector>

#include "sampler/r_matrix.hpp"
#include "sampler/types.hpp"

namespace tessera::sampler {

// The length in mm of one unit of r^scale: sqrt(sum_i w_i pi a_i b_i) over the spaced
// proxies, w_i the normalised ratios; about 0.7 of the mean spacing of a dense union.
double class_separation_unit(const std::vector<ClassParams>& classes);

// Axes (a', b') of the metric ellipse of a pair of classes (eq. 3.6, 3.7):
//   a' = m (s_i a_i + s_j a_j),  b' = m (s_i b_i + s_j b_j),
//   m = max(1, r^scale(i,j) u / sqrt((s_i a_i + s_j a_j)(s_i b_i + s_j b_j))),
// s the class spacing and u = class_separation_unit(). Two differences from the thesis:
// - it averages the two proxies' sizes, which with r^scale = 1 lets proxies overlap by
//   half their size; our a, b are proxy semi-axes, so we add them, and d = 1 is where
//   two equally turned proxies touch when m = spacing = 1;
// - it multiplies sizes by r^scale itself, which makes the exclusion distance of a class
//   grow with both its rarity and its size, so that with classes of different sizes a
//   big rare class blocks everything and a small common one clumps in the gaps (its
//   exclusion being tiny next to its mean spacing). We turn r^scale into mm with the
//   union's expected spacing u (Wei's r-matrix is a matrix of distances at the target
//   densities) and never below touching. For classes of equal size, m = max(1,
//   0.89 r^scale) for circles: close to the thesis.
Vec2 metric_axes(int class_i, int class_j, const RMatrix& rm, const std::vector<ClassParams>& classes);

// eq. 3.5: |diag(1/a', 1/b') R(-p_theta) (q - p)|, the offset of q seen in p's local frame
// (q shifted by offset, for toroidal images). Asymmetric: it uses p's angle only.
double distance(const Sample& p, const Sample& q, const RMatrix& rm, const std::vector<ClassParams>& classes,
                Vec2 offset = {});

// eq. 3.4: p and q conflict iff d(p, q) < 1 or d(q, p) < 1.
bool metric_conflict(const Sample& p, const Sample& q, const RMatrix& rm, const std::vector<ClassParams>& classes,
                     Vec2 offset = {});

}  // namespace tessera::sampler
