// Ou & Luo two-colour harmony model (Color Res. Appl. 31(3), 2006), as used by the thesis
// (appendix B.4, eq. B.1): CH = H_C + H_L + H_H, including the full hue term
// H_SY = E_C (H_S + E_Y) with E_Y = ((0.22 L* - 12.8) / 10) exp((90 - h)/10 - exp((90 - h)/10)),
// which the thesis names but does not write out. CIELAB inputs (L* 0..100).
#pragma once
#include "core/colour.hpp"

namespace tessera::palette {

// The single-colour part of the hue term, H_SY, from CIELAB lightness, chroma, hue (degrees).
double ou_luo_hue_term(double L, double C, double h_deg);
// The same from CIELAB L*, a*, b* and the hue in degrees (atan2(b, a), precomputed): no
// trigonometric call, since sin and cos of the hue are b/C and a/C.
double ou_luo_hue_term(const Lab& lab, double C, double h_deg);

// CH for two colours, given their CIELAB coordinates, chroma and precomputed H_SY.
double ou_luo_harmony(const Lab& x, double chroma_x, double hsy_x, const Lab& y, double chroma_y, double hsy_y);

// CH for two colours.
double ou_luo_harmony(const Lab& x, const Lab& y);

}  // namespace tessera::palette
