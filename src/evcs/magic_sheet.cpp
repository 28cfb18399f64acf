// Magic Sheet sets (thesis ch. 5): inputs halftoned (§5.3.2) or thresholded, colour split
// into C, M, Y planes that are halftoned and encoded separately (§5.3.4), each plane encoded
// by Algorithm 3 and optionally optimised (Appendix C.1), then measured by the Tables 5.2 /
// 5.3 protocol. What differs: one common sheet serves any number of shares (§5.4.4), and the
// report adds the stacks' correlation with their secrets and the leakage of single sheets.
#include "evcs/magic_sheet.hpp"

#include <chrono>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "evcs/halftone.hpp"
#include "evcs/leakage.hpp"
#include "core/parallel.hpp"
#include "evcs/quality.hpp"

namespace tessera::evcs {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

cv::Mat1b thresholded(const cv::Mat1f& tone) { return cv::Mat1b(tone >= 0.5f) / 255; }

// The dots of a plane: halftoned, or thresholded (binary).
cv::Mat1b plane_bits(const cv::Mat1f& tone, const MagicSheetInputs& in, Rng rng) {
    if (in.mode == SheetMode::binary) return thresholded(tone);
    if (in.halftone == Halftone::zhou_fang) return halftone_zhou_fang(tone, rng);
    return halftone_ostromoukhov(tone);
}

// A secret's dots on squares of `cell` blocks (arrangement.hpp): its plane halftoned (or
// thresholded) at 1 / cell of the input resolution, each dot repeated over its square.
cv::Mat1b secret_bits(const cv::Mat1f& tone, int cell, const MagicSheetInputs& in, Rng rng) {
    if (cell == 1) return plane_bits(tone, in, rng);
    cv::Mat1f coarse;
    cv::resize(tone, coarse, {(tone.cols + cell - 1) / cell, (tone.rows + cell - 1) / cell}, 0, 0, cv::INTER_AREA);
    cv::Mat1b bits;
    cv::resize(plane_bits(coarse, in, rng), bits, {}, cell, cell, cv::INTER_NEAREST);
    return bits(cv::Rect(0, 0, tone.cols, tone.rows)).clone();
}

// Plane ch of an image (R, G, B: the light the C, M, Y inks take away), one at a time: every
// plane of every input at once would be 4 bytes a pixel each.
cv::Mat1f plane_of(const cv::Mat& image, SheetMode mode, std::size_t ch) {
    return input_plane(image, mode == SheetMode::color ? static_cast<int>(ch) : kLuma);
}

std::vector<cv::Mat1f> planes_of(const cv::Mat& image, SheetMode mode) {
    std::vector<cv::Mat1f> planes;
    for (std::size_t ch = 0; ch < (mode == SheetMode::color ? 3u : 1u); ++ch) planes.push_back(plane_of(image, mode, ch));
    return planes;
}

// Luma as OpenCV's RGB -> grey (the thesis compares colour results in grey).
cv::Mat1f luma(const std::vector<cv::Mat1f>& rgb) {
    if (rgb.size() == 1) return rgb[0];
    return 0.299f * rgb[0] + 0.587f * rgb[1] + 0.114f * rgb[2];
}

// The tones sheet k (common first) is made to look like in channel ch: its cover's plane
// (binary: its thresholded dots'). These and the lumas below are remade from the inputs where
// they are needed, not kept: each is 4 bytes an input pixel.
cv::Mat1f cover_tone(const MagicSheetInputs& in, std::size_t k, std::size_t ch) {
    const cv::Mat1f plane = plane_of(k == 0 ? in.common : in.covers[k - 1], in.mode, ch);
    return in.mode == SheetMode::binary ? sheet_tone(thresholded(plane)) : plane;
}

cv::Mat1f cover_luma(const MagicSheetInputs& in, std::size_t k) {
    std::vector<cv::Mat1f> planes;
    for (std::size_t ch = 0; ch < (in.mode == SheetMode::color ? 3u : 1u); ++ch) planes.push_back(cover_tone(in, k, ch));
    return luma(planes);
}

// The sheet's tones (luma of its planes) band by band: the whole sheet as floats would be
// 16 times the input's pixels in bytes.
SheetRows sheet_luma(const SheetPlanes& sheet) {
    return [&sheet](int y0, int y1) {
        std::vector<cv::Mat1f> tones;
        for (const cv::Mat1b& p : sheet) tones.push_back(sheet_tone(p.rowRange(y0, y1)));
        return luma(tones);
    };
}

void check_inputs(const MagicSheetInputs& in) {
    if (in.covers.empty() || in.covers.size() != in.secrets.size())
        throw std::invalid_argument("a magic sheet needs at least one share and one secret per share");
    const auto fits = [&](const cv::Mat& m) {
        return m.size() == in.common.size() && m.depth() == CV_8U &&
               (m.channels() == 1 || m.channels() == 3 || m.channels() == 4);
    };
    bool all = fits(in.common);
    for (const auto* set : {&in.covers, &in.secrets})
        for (const cv::Mat& m : *set) all = all && fits(m);
    if (!all) throw std::invalid_argument("magic sheet images must all have one size and be 8-bit grey, RGB or RGBA");
}

std::vector<SheetPlanes> expand(const std::vector<BlockShares>& channels) {
    std::vector<SheetPlanes> sheets(1 + channels[0].shares.size());
    for (const BlockShares& ch : channels) {
        sheets[0].push_back(expand_blocks(ch.common));
        for (std::size_t i = 0; i < ch.shares.size(); ++i) sheets[i + 1].push_back(expand_blocks(ch.shares[i]));
    }
    return sheets;
}

std::vector<SheetFigures> figures(const std::vector<SheetPlanes>& sheets, const MagicSheetInputs& in, int threads) {
    std::vector<SheetFigures> out(sheets.size());
    parallel_for(static_cast<int>(sheets.size()), threads, [&](int k) {
        const Quality q = sheet_quality(sheet_luma(sheets[k]), sheets[k][0].cols, sheets[k][0].rows, cover_luma(in, k));
        out[k] = {q.mssim, q.psnr_db};
    });
    return out;
}

BlockShares deep_copy(const BlockShares& b) {
    BlockShares c{b.common.clone(), {}};
    for (const cv::Mat1b& s : b.shares) c.shares.push_back(s.clone());
    return c;
}

double leakage(const std::vector<BinaryInputs>& bits, const std::vector<BlockShares>& channels) {
    double worst = 0;
    for (std::size_t c = 0; c < bits.size(); ++c) worst = std::max(worst, leakage_bits(bits[c], channels[c]));
    return worst;
}

}  // namespace

MagicSheetSet make_magic_sheets(const MagicSheetInputs& in, bool optimise, const OptimiseOptions& options,
                                const Rng& rng) {
    check_inputs(in);
    const ArrangementScheme& arrangement = scheme(in.arrangement);
    if (optimise && !arrangement.optimizable)
        throw std::invalid_argument(std::string("the ") + name_of(kArrangementNames, in.arrangement) +
                                    " arrangement cannot be optimised");
    const std::size_t n = in.covers.size();

    const Clock::time_point t0 = Clock::now();
    // Per channel: dots of every sheet's cover (common first) and of the secrets.
    std::vector<BinaryInputs> bits;
    const std::size_t channels = in.mode == SheetMode::color ? 3 : 1;
    std::vector<BlockShares> encoded;
    for (std::size_t ch = 0; ch < channels; ++ch) {
        BinaryInputs b;
        // Each image plane halftones with its own stream (only Zhou-Fang draws from it).
        auto plane_rng = [&](std::size_t image) { return rng.derive(1000 + 16 * image + ch); };
        for (std::size_t k = 0; k <= n; ++k)
            (k == 0 ? b.common : b.covers.emplace_back()) =
                plane_bits(plane_of(k == 0 ? in.common : in.covers[k - 1], in.mode, ch), in, plane_rng(k));
        for (std::size_t i = 0; i < n; ++i)
            b.secrets.push_back(
                secret_bits(plane_of(in.secrets[i], in.mode, ch), arrangement.secret_cell, in, plane_rng(n + 1 + i)));
        Rng channel_rng = rng.derive(ch);
        encoded.push_back(arrangement.encode(b, channel_rng));
        bits.push_back(std::move(b));
    }
    MagicSheetSet set;
    set.report.encode_seconds = seconds_since(t0);

    set.report.leakage_unoptimised = leakage(bits, encoded);
    // The dots are for optimising only, the blocks too once the sheets are made (here and
    // below: each is a byte an input pixel and plane).
    if (!optimise) bits.clear();
    set.sheets = expand(encoded);
    if (!optimise) encoded.clear();
    set.report.unoptimised = figures(set.sheets, in, options.threads);

    if (optimise) {
        set.sheets.clear();  // remade from the optimised blocks
        const Clock::time_point t1 = Clock::now();
        for (std::size_t ch = 0; ch < channels; ++ch) {
            std::vector<cv::Mat1f> tones;  // one channel's at a time
            for (std::size_t k = 0; k <= n; ++k) tones.push_back(cover_tone(in, k, ch));
            const BlockShares start = deep_copy(encoded[ch]);
            OptimiseOptions o = options;
            for (int attempt = 0;; ++attempt) {
                optimise_shares(bits[ch], tones, encoded[ch], o, rng.derive(100 + ch));
                if (leakage_bits(bits[ch], encoded[ch]) <= options.max_leakage) break;
                encoded[ch] = deep_copy(start);
                if (attempt == 2) {
                    set.report.leakage_fallback = true;
                    break;
                }
                ++set.report.leakage_retries;
                o.leakage_weight = std::max(o.leakage_weight, 0.1) * 10;
            }
        }
        set.report.optimise_seconds = seconds_since(t1);
        set.report.leakage_optimised = leakage(bits, encoded);
        bits.clear();
        set.sheets = expand(encoded);
        encoded.clear();
        set.report.optimised = figures(set.sheets, in, options.threads);
    }

    // Stacks are made a band at a time (stacked()): all of them would be a sheet each.
    set.report.stack_secret_correlation.resize(n);
    std::vector<std::unique_ptr<StackAlignment>> alignment(n);
    parallel_for(static_cast<int>(n), options.threads, [&](int i) {
        const SheetPlanes& key = set.sheets[0];
        const SheetPlanes& picture = set.sheets[i + 1];
        const SheetRows rows = [&](int y0, int y1) {
            std::vector<cv::Mat1f> tones;
            for (std::size_t ch = 0; ch < channels; ++ch)
                tones.push_back(sheet_tone(stack_sheets(key[ch].rowRange(y0, y1), picture[ch].rowRange(y0, y1))));
            return luma(tones);
        };
        const cv::Mat1f secret = luma(planes_of(in.secrets[i], in.mode));
        set.report.stack_secret_correlation[i] = blurred_correlation(rows, key[0].cols, key[0].rows, secret);
        alignment[i] = std::make_unique<StackAlignment>(key, picture, secret);
    });
    for (auto& a : alignment) set.alignment.push_back(std::move(*a));
    return set;
}

cv::Mat1f input_plane(const cv::Mat& image, int channel) {
    const int n = image.channels();
    cv::Mat1f out(image.size());
    for (int y = 0; y < image.rows; ++y) {
        const std::uint8_t* p = image.ptr<std::uint8_t>(y);
        for (int x = 0; x < image.cols; ++x, p += n) {
            // Grey is R = G = B; without alpha a = 1, which leaves the colour exactly as it is.
            const float a = n == 4 ? p[3] / 255.f : 1.f;
            float rgb[3];
            for (int c = 0; c < 3; ++c) rgb[c] = (p[n == 1 ? 0 : c] / 255.f) * a + (1 - a);  // over white
            out(y, x) = channel == kLuma ? 0.299f * rgb[0] + 0.587f * rgb[1] + 0.114f * rgb[2] : rgb[channel];
        }
    }
    return out;
}

SheetPlanes stacked(const SheetPlanes& key, const SheetPlanes& picture) {
    SheetPlanes stack;
    for (std::size_t ch = 0; ch < key.size(); ++ch) stack.push_back(stack_sheets(key[ch], picture[ch]));
    return stack;
}

Image preview_indices(const SheetPlanes& sheet, const SheetPlanes* over) {
    Image out(sheet[0].cols, sheet[0].rows, 1);
    for (std::size_t c = 0; c < sheet.size(); ++c)
        for (int y = 0; y < out.height; ++y) {
            const std::uint8_t* s = sheet[c][y];
            const std::uint8_t* o = over ? (*over)[c][y] : nullptr;
            std::uint8_t* row = out.at(0, y);
            for (int x = 0; x < out.width; ++x)
                row[x] |= static_cast<std::uint8_t>(((o ? s[x] & o[x] : s[x]) & 1) << c);
        }
    return out;
}

std::vector<std::array<std::uint8_t, 3>> preview_palette(std::size_t planes) {
    std::vector<std::array<std::uint8_t, 3>> palette(std::size_t(1) << planes);
    for (std::size_t i = 0; i < palette.size(); ++i)
        for (std::size_t ch = 0; ch < 3; ++ch)  // no cyan ink leaves red light, and so on
            palette[i][ch] = (i >> (planes == 1 ? 0 : ch)) & 1 ? 255 : 0;
    return palette;
}

Image preview_image(const SheetPlanes& sheet) {
    const Image indices = preview_indices(sheet);
    const auto palette = preview_palette(sheet.size());
    Image out(indices.width, indices.height, 3);
    for (std::size_t i = 0; i < indices.pixels.size(); ++i)
        std::copy_n(palette[indices.pixels[i]].data(), 3, &out.pixels[3 * i]);
    return out;
}

}  // namespace tessera::evcs
