#include "palette/palette_csv.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>

namespace tessera::palette {

namespace {

struct Field {
    std::string text;
    int column = 0;  // 1-based character column where the field starts
};

// Splits one CSV record (RFC 4180 quoting, no embedded newlines in this data).
std::vector<Field> split_csv(const std::string& line) {
    std::vector<Field> fields;
    size_t i = 0;
    for (;;) {
        Field f;
        f.column = static_cast<int>(i) + 1;
        if (i < line.size() && line[i] == '"') {
            ++i;
            while (i < line.size()) {
                if (line[i] == '"') {
                    if (i + 1 < line.size() && line[i + 1] == '"') {
                        f.text += '"';
                        i += 2;
                        continue;
                    }
                    ++i;
                    break;
                }
                f.text += line[i++];
            }
            while (i < line.size() && line[i] != ',') ++i;
        } else {
            while (i < line.size() && line[i] != ',') f.text += line[i++];
        }
        fields.push_back(std::move(f));
        if (i >= line.size()) break;
        ++i;  // the comma
    }
    return fields;
}

std::string trim(const std::string& s) {
    size_t a = 0, b = s.size();
    while (a < b && (s[a] == ' ' || s[a] == '\t')) ++a;
    while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t' || s[b - 1] == '\r')) --b;
    return s.substr(a, b - a);
}

}  // namespace

std::vector<PaletteRow> read_palette_csv(const std::filesystem::path& file, bool require_rating) {
    const std::string name = file.string();
    std::ifstream in(file);
    if (!in) throw Error("cannot read palette table", {name});
    std::string line;
    if (!std::getline(in, line)) throw Error("empty file (expected a header with c1..cN)", {name, 1, 1});
    const auto header = split_csv(line);
    std::vector<int> colour_col;  // colour_col[k] = field index of c(k+1)
    int rating_col = -1, normalized_col = -1;
    for (int k = 1; k <= kMaxPaletteSize; ++k) {
        for (size_t f = 0; f < header.size(); ++f)
            if (trim(header[f].text) == "c" + std::to_string(k)) {
                colour_col.push_back(static_cast<int>(f));
                break;
            }
        if (static_cast<int>(colour_col.size()) < k) break;
    }
    for (size_t f = 0; f < header.size(); ++f) {
        const std::string h = trim(header[f].text);
        if (h == "rating") rating_col = static_cast<int>(f);
        if (h == "user_normalized") normalized_col = static_cast<int>(f);
        if (h == "c" + std::to_string(kMaxPaletteSize + 1))
            throw Error("column " + h + ": a palette has at most " + std::to_string(kMaxPaletteSize) + " colours",
                        {name, 1, header[f].column});
    }
    if (colour_col.empty()) throw Error("missing column 'c1' (colour columns are c1, c2, ...)", {name, 1, 1});
    if (require_rating && rating_col < 0) throw Error("missing column 'rating'", {name, 1, 1});

    std::vector<PaletteRow> rows;
    int line_no = 1;
    while (std::getline(in, line)) {
        ++line_no;
        if (trim(line).empty()) continue;
        const auto fields = split_csv(line);
        PaletteRow row;
        row.line = line_no;
        const int end_col = static_cast<int>(line.size()) + 1;
        for (size_t k = 0; k < colour_col.size(); ++k) {
            const int f = colour_col[k];
            if (f >= static_cast<int>(fields.size())) {
                if (k == 0) throw Error("missing column c1 in this row", {name, line_no, end_col});
                break;
            }
            const std::string text = trim(fields[f].text);
            if (text.empty()) continue;
            Rgb c;
            if (!parse_hex(text, c))
                throw Error("malformed colour '" + text + "' in column c" + std::to_string(k + 1),
                            {name, line_no, fields[f].column});
            row.palette.push(c, {name, line_no, fields[f].column});
        }
        if (row.palette.size == 0) throw Error("empty palette", {name, line_no, 1});
        // An optional number column: NaN when the table has none.
        auto number = [&](int col, const std::string& what) {
            if (col < 0) return std::numeric_limits<double>::quiet_NaN();
            if (col >= static_cast<int>(fields.size()))
                throw Error("missing column '" + what + "' in this row", {name, line_no, end_col});
            const std::string text = trim(fields[col].text);
            char* end = nullptr;
            const double v = std::strtod(text.c_str(), &end);
            if (text.empty() || *end != '\0' || !std::isfinite(v))
                throw Error("malformed " + what + " '" + text + "'", {name, line_no, fields[col].column});
            return v;
        };
        row.rating = number(rating_col, "rating");
        row.user_normalized = number(normalized_col, "user_normalized");
        rows.push_back(row);
    }
    return rows;
}

}  // namespace tessera::palette
