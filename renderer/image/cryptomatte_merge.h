// RankedCoverageMerge: a Cryptomatte layer (image/cryptomatte.h) merged from the parts of an spp
// split (penumbra merge). A part of m of the n samples holds per pixel its ranked (id, coverage)
// pairs, coverage = its samples on the id / m; weighted by m/n and summed per id over the parts
// they make the id's samples over all n / n — the whole render's coverage (up to float rounding)
// for every id no part dropped past its last rank (pixels of more than kCryptomatteRanks ids).
// Re-ranked by coverage, the top kCryptomatteRanks are kept. Ties rank by the id's bits: the
// render ranks them by material or object index, which a file does not hold.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace penumbra {

class RankedCoverageMerge {
  public:
    explicit RankedCoverageMerge(size_t pixels) : pixels_(pixels) {}

    // A part's (id, coverage) pair of pixel i, the coverage already weighted by the part's share.
    void add(size_t i, float id, float coverage);
    // Pixel i's 2·kCryptomatteRanks floats (id, coverage, id, …), ranked, zeros past its ids.
    void ranks(size_t i, float* pairs) const;

  private:
    std::vector<std::vector<std::pair<float, float>>> pixels_;
};

// The channel holding rank r's id (or its coverage) in layer `layer` ("CryptoMaterial"): pairs
// two to an RGBA layer <layer>00, <layer>01, …, the id in R or B and its coverage in G or A.
std::string cryptomatteChannel(const std::string& layer, int rank, bool coverage);

}  // namespace penumbra
