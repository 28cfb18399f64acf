// Zhou and Fang, "Improving Mid-tone Quality of Variable-Coefficient Error Diffusion Using
// Threshold Modulation", SIGGRAPH 2003: diffusion weights {right, down-behind, down} and
// threshold-modulation strengths given at key input levels and linearly interpolated between
// them (levels 128..255 mirror 127..0). The key values are the paper's, as in the authors'
// public implementation (TMED); tests/evcs/halftone_test.cpp checks interpolated levels
// against that implementation's table.
#pragma once
#include <array>

namespace tessera::evcs {

struct ZhouFangKey {
    int level;
    double right, down_behind, down;
};

inline constexpr std::array<ZhouFangKey, 19> kZhouFangWeights = {{
    {0, 0.722222, 0.000000, 0.277778},   {1, 0.722562, 0.000000, 0.277438},   {2, 0.682418, 0.000915, 0.316668},
    {3, 0.637626, 0.000000, 0.362374},   {4, 0.619999, 0.000000, 0.380001},   {10, 0.539424, 0.227902, 0.232674},
    {22, 0.466135, 0.319173, 0.214692},  {32, 0.474825, 0.306173, 0.219002},  {40, 0.459599, 0.240895, 0.299506},
    {44, 0.430322, 0.421390, 0.148288},  {64, 0.364114, 0.432194, 0.203692},  {72, 0.384778, 0.538441, 0.076782},
    {77, 0.405038, 0.515480, 0.079482},  {85, 0.358654, 0.341083, 0.300263},  {95, 0.341173, 0.368994, 0.289833},
    {102, 0.351327, 0.360597, 0.288076}, {107, 0.329547, 0.376208, 0.294246}, {112, 0.333603, 0.379544, 0.286853},
    {127, 0.352694, 0.360664, 0.286643},
}};

struct StrengthKey {
    int level;
    double strength;
};

inline constexpr std::array<StrengthKey, 10> kZhouFangStrength = {{
    {0, 0.00}, {44, 0.34}, {64, 0.50}, {80, 1.00}, {85, 1.00},
    {95, 0.17}, {102, 0.50}, {107, 0.70}, {112, 0.79}, {127, 1.00},
}};

}  // namespace tessera::evcs
