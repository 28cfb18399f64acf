// Gradation features (thesis appendix B.5): how well a channel follows a straight line along
// the palette's order, as the R^2 of a linear regression of the channel on the colour index
// (the same for ascending and descending order). Hue is unwrapped along the palette first
// (each step taken the short way round the circle) so that a gradation through 0° counts.
#pragma once

namespace tessera::palette {

// R^2 of y[i] ~ a + b i; 0 when there are fewer than two values or y is constant.
double gradation_r2(const double* y, int n);

// R^2 of the unwrapped hues (degrees).
double hue_gradation_r2(const double* hue_deg, int n);

}  // namespace tessera::palette
