// Colour spaces: sRGB (gamma-encoded, 0..1) <-> linear RGB <-> XYZ (D65) <-> CIELAB <-> LCh,
// and HSV. CIEDE2000 colour difference (Sharma, Wu, Dalal 2005).
#pragma once
#include <string>
#include <string_view>

namespace tessera {

struct Rgb { double r = 0, g = 0, b = 0; };  // sRGB, gamma-encoded, each in [0, 1]
struct Xyz { double x = 0, y = 0, z = 0; };  // D65, Y of white = 1
struct Lab { double L = 0, a = 0, b = 0; };  // CIELAB, D65 white
struct Lch { double L = 0, C = 0, h = 0; };  // h in degrees [0, 360)
struct Hsv { double h = 0, s = 0, v = 0; };  // h in degrees [0, 360), s and v in [0, 1]

double srgb_to_linear(double c);
double linear_to_srgb(double c);
Xyz linear_rgb_to_xyz(const Rgb& linear);
Rgb xyz_to_linear_rgb(const Xyz& xyz);
Lab xyz_to_lab(const Xyz& xyz);
Xyz lab_to_xyz(const Lab& lab);
Lch lab_to_lch(const Lab& lab);
Lab lch_to_lab(const Lch& lch);
Lab rgb_to_lab(const Rgb& srgb);
Rgb lab_to_rgb(const Lab& lab);  // not clamped: out-of-gamut colours leave [0, 1]
Hsv rgb_to_hsv(const Rgb& srgb);
Rgb hsv_to_rgb(const Hsv& hsv);
bool in_gamut(const Rgb& c, double eps = 1e-9);
Rgb clamp01(const Rgb& c);

// CIEDE2000 with kL = kC = kH = 1.
double ciede2000(const Lab& x, const Lab& y);

// "#RRGGBB" or "RRGGBB", either case. Returns false on anything else.
bool parse_hex(std::string_view text, Rgb& out);
std::string to_hex(const Rgb& c);  // "#RRGGBB", upper case, rounded and clamped

}  // namespace tessera
