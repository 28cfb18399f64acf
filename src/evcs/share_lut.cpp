// Thesis §5.3.1: enumerate every share combination once and look valid blocks up from it.
#include "evcs/share_lut.hpp"

namespace tessera::evcs {

ShareLut::ShareLut() {
    for (int p = 0; p < 16; ++p)
        for (bool white : {false, true})
            if (white_count(static_cast<Pattern>(p)) == share_whites(white))
                blocks_[white].push_back(static_cast<Pattern>(p));
    for (bool common_white : {false, true})
        for (Pattern c : blocks_[common_white])
            for (bool share_white : {false, true})
                for (bool secret_white : {false, true})
                    for (Pattern s : blocks_[share_white])
                        if (obeys_lut(s, c, share_white, common_white, secret_white))
                            partners_[c][share_white][secret_white].push_back(s);
}

const ShareLut& share_lut() {
    static const ShareLut lut;
    return lut;
}

}  // namespace tessera::evcs
