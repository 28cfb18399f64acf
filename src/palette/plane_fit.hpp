// PCA plane features (O'Donovan et al. 2011, kept by the thesis, appendix B.2, PF): a plane
// fitted to a palette's colours in one 3-D colour space by orthogonal regression. Outputs the
// plane normal (3), the fraction of variance along each principal axis, largest first (3),
// and the sum of squared distances of the colours to the plane (1).
//
// The 2011 code leaves the normal's sign to its SVD; here the largest-magnitude component is
// made positive so that the feature is a function of the palette. Degenerate palettes, which
// the 2011 model never saw (one colour, or collinear colours), get a defined value: a normal
// perpendicular to the line and closest to the third axis, and zero variance fractions when
// the colours coincide.
#pragma once
#include "palette/channel_stats.hpp"

namespace tessera::palette {

constexpr int kPlaneFeatureCount = 7;

void plane_features(const Point3* points, int n, double* out);

}  // namespace tessera::palette
