// The samples CSV of a tile: x_mm,y_mm,class,angle_deg,a_mm,b_mm, one row per placed element.
// Positions are in the tile (origin top-left, y down, as in the SVG/PDF output); angle_deg is the
// direction θ of the proxy's a axis: (cos θ, sin θ) in those y-down coordinates.
#pragma once
#include <string>
#include <vector>

#include "sampler/sampler.hpp"

namespace tessera::job {

std::string samples_csv(const std::vector<sampler::Sample>& samples);

}  // namespace tessera::job
