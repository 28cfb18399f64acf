// Palette tables in CSV, in the format of the MTurk and Kuler sets (O'Donovan et al. 2011):
// a header naming the colour columns c1, c2, ... (up to c12) and optionally `rating` and
// `user_normalized` (the mean of per-rater z-scores in the MTurk set); other
// columns (id, name, ...) are ignored. Quoted fields ("a, ""b""") are understood. Empty
// trailing colour cells give a shorter palette.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "palette/palette.hpp"

namespace tessera::palette {

struct PaletteRow {
    Palette palette;
    double rating = 0;           // NaN when the table has no rating column
    double user_normalized = 0;  // NaN when the table has no user_normalized column
    int line = 0;       // 1-based line in the file
};

// Throws tessera::Error with FILE:LINE:COL for a missing column, a malformed colour or
// rating, an empty palette, or a file that cannot be read.
std::vector<PaletteRow> read_palette_csv(const std::filesystem::path& file, bool require_rating);

}  // namespace tessera::palette
