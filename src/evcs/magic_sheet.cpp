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

// One plane of every input image: its tone and its dots.
struct Plane {
    cv::Mat1f tone;
    cv::Mat1b bits;
};

Plane make_plane(const cv::Mat1f& tone, const MagicSheetInputs& in, Rng rng) {
    Plane p{tone, {}};
    if (in.mode == SheetMode::binary) {
        p.bits = tone >= 0.5f;
        p.bits /= 255;
        p.tone = sheet_tone(p.bits);
    } else if (in.halftone == Halftone::zhou_fang) {
        p.bits = halftone_zhou_fang(tone, rng);
    } else {
        p.bits = halftone_ostromoukhov(tone);
    }
    return p;
}

// A secret's dots on squares of `cell` blocks (arrangement.hpp): its plane halftoned (or
// thresholded) at 1 / cell of the input resolution, each dot repeated over its square.
cv::Mat1b secret_bits(const cv::Mat1f& tone, int cell, const MagicSheetInputs& in, Rng rng) {
    if (cell == 1) return make_plane(tone, in, rng).bits;
    cv::Mat1f coarse;
    cv::resize(tone, coarse, {(tone.cols + cell - 1) / cell, (tone.rows + cell - 1) / cell}, 0, 0, cv::INTER_AREA);
    cv::Mat1b bits;
    cv::resize(make_plane(coarse, in, rng).bits, bits, {}, cell, cell, cv::INTER_NEAREST);
    return bits(cv::Rect(0, 0, tone.cols, tone.rows)).clone();
}

// Plane ch of an image (R, G, B: the light the C, M, Y inks take away), one at a time: every
// plane of every input at once would be 4 bytes a pixel each.
cv::Mat1f plane_of(const cv::Mat& image, SheetMode mode, std::size_t ch) {
    if (mode != SheetMode::color) return image;
    cv::Mat1f plane;
    cv::extractChannel(image, plane, static_cast<int>(ch));
    return plane;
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
    const int type = in.mode == SheetMode::color ? CV_32FC3 : CV_32FC1;
    for (const auto* set : {&in.covers, &in.secrets})
        for (const cv::Mat& m : *set)
            if (m.size() != in.common.size() || m.type() != type || in.common.type() != type)
                throw std::invalid_argument("magic sheet images must all have one size and type");
}

std::vector<SheetPlanes> expand(const std::vector<BlockShares>& channels) {
    std::vector<SheetPlanes> sheets(1 + channels[0].shares.size());
    for (const BlockShares& ch : channels) {
        sheets[0].push_back(expand_blocks(ch.common));
        for (std::size_t i = 0; i < ch.shares.size(); ++i) sheets[i + 1].push_back(expand_blocks(ch.shares[i]));
    }
    return sheets;
}

std::vector<SheetFigures> figures(const std::vector<SheetPlanes>& sheets, const std::vector<cv::Mat1f>& cover_luma,
                                  int threads) {
    std::vector<SheetFigures> out(sheets.size());
    parallel_for(static_cast<int>(sheets.size()), threads, [&](int k) {
        const Quality q = sheet_quality(sheet_luma(sheets[k]), sheets[k][0].cols, sheets[k][0].rows, cover_luma[k]);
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
    std::vector<const cv::Mat*> sheet_covers = {&in.common};
    for (const cv::Mat& c : in.covers) sheet_covers.push_back(&c);

    const Clock::time_point t0 = Clock::now();
    // Only the secrets' luma is needed beyond their dots.
    std::vector<cv::Mat1f> secret_luma;
    for (const cv::Mat& s : in.secrets) secret_luma.push_back(luma(planes_of(s, in.mode)));
    // Per channel: tones and dots of every sheet's cover (common first) and of the secrets.
    std::vector<std::vector<cv::Mat1f>> channel_tones;
    std::vector<BinaryInputs> bits;
    const std::size_t channels = in.mode == SheetMode::color ? 3 : 1;
    std::vector<BlockShares> encoded;
    for (std::size_t ch = 0; ch < channels; ++ch) {
        BinaryInputs b;
        std::vector<cv::Mat1f> tones;
        // Each image plane halftones with its own stream (only Zhou-Fang draws from it).
        auto plane_rng = [&](std::size_t image) { return rng.derive(1000 + 16 * image + ch); };
        for (std::size_t k = 0; k <= n; ++k) {
            const Plane p = make_plane(plane_of(*sheet_covers[k], in.mode, ch), in, plane_rng(k));
            (k == 0 ? b.common : b.covers.emplace_back()) = p.bits;
            tones.push_back(p.tone);
        }
        for (std::size_t i = 0; i < n; ++i)
            b.secrets.push_back(
                secret_bits(plane_of(in.secrets[i], in.mode, ch), arrangement.secret_cell, in, plane_rng(n + 1 + i)));
        Rng channel_rng = rng.derive(ch);
        encoded.push_back(arrangement.encode(b, channel_rng));
        bits.push_back(std::move(b));
        channel_tones.push_back(std::move(tones));
    }
    MagicSheetSet set;
    set.report.encode_seconds = seconds_since(t0);

    std::vector<cv::Mat1f> cover_luma;
    for (std::size_t k = 0; k <= n; ++k) {
        std::vector<cv::Mat1f> planes;
        for (std::size_t ch = 0; ch < channels; ++ch) planes.push_back(channel_tones[ch][k]);
        cover_luma.push_back(luma(planes));
    }
    // The cover tones, dots and blocks are for optimising only: gone before the sheets are
    // made and the figures' bands.
    if (!optimise) channel_tones.clear();
    set.sheets = expand(encoded);
    set.report.leakage_unoptimised = leakage(bits, encoded);
    if (!optimise) {
        bits.clear();
        encoded.clear();
    }
    set.report.unoptimised = figures(set.sheets, cover_luma, options.threads);

    if (optimise) {
        const Clock::time_point t1 = Clock::now();
        for (std::size_t ch = 0; ch < channels; ++ch) {
            const BlockShares start = deep_copy(encoded[ch]);
            OptimiseOptions o = options;
            for (int attempt = 0;; ++attempt) {
                optimise_shares(bits[ch], channel_tones[ch], encoded[ch], o, rng.derive(100 + ch));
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
        set.sheets = expand(encoded);
        set.report.optimised = figures(set.sheets, cover_luma, options.threads);
        set.report.leakage_optimised = leakage(bits, encoded);
    }

    // The cover tones and dots were for encoding and optimising.
    channel_tones.clear();
    bits.clear();
    // Stacks are made a band at a time (stacked()): all of them would be a sheet each.
    for (std::size_t i = 0; i < n; ++i) {
        const SheetPlanes& key = set.sheets[0];
        const SheetPlanes& picture = set.sheets[i + 1];
        const SheetRows rows = [&](int y0, int y1) {
            std::vector<cv::Mat1f> tones;
            for (std::size_t ch = 0; ch < channels; ++ch)
                tones.push_back(sheet_tone(stack_sheets(key[ch].rowRange(y0, y1), picture[ch].rowRange(y0, y1))));
            return luma(tones);
        };
        set.report.stack_secret_correlation.push_back(
            blurred_correlation(rows, key[0].cols, key[0].rows, secret_luma[i]));
    }
    std::vector<std::unique_ptr<StackAlignment>> alignment(n);
    parallel_for(static_cast<int>(n), options.threads, [&](int i) {
        alignment[i] = std::make_unique<StackAlignment>(set.sheets[0], set.sheets[i + 1], secret_luma[i]);
    });
    for (auto& a : alignment) set.alignment.push_back(std::move(*a));
    return set;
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
