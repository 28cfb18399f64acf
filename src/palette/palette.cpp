#include "palette/palette.hpp"

namespace tessera::palette {

void Palette::push(const Rgb& c, const SourcePos& pos) {
    if (size >= kMaxPaletteSize)
        throw Error("a palette has at most " + std::to_string(kMaxPaletteSize) + " colours", pos);
    colours[size++] = c;
}

Palette parse_palette(std::string_view text, const SourcePos& pos) {
    Palette p;
    size_t i = 0;
    while (i < text.size()) {
        if (text[i] == ' ' || text[i] == ',' || text[i] == '\t') {
            ++i;
            continue;
        }
        size_t j = i;
        while (j < text.size() && text[j] != ' ' && text[j] != ',' && text[j] != '\t') ++j;
        const std::string_view token = text.substr(i, j - i);
        Rgb c;
        if (!parse_hex(token, c)) throw Error("malformed colour '" + std::string(token) + "' (expected #RRGGBB)", pos);
        p.push(c, pos);
        i = j;
    }
    if (p.size == 0) throw Error("empty palette (expected 1 to " + std::to_string(kMaxPaletteSize) + " colours)", pos);
    return p;
}

std::string palette_to_hex_list(const Palette& p, const char* separator) {
    std::string s;
    for (int i = 0; i < p.size; ++i) {
        if (i) s += separator;
        s += to_hex(p[i]);
    }
    return s;
}

}  // namespace tessera::palette
