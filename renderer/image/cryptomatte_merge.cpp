#include "image/cryptomatte_merge.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "image/cryptomatte.h"

namespace penumbra {

void RankedCoverageMerge::add(size_t i, float id, float coverage) {
    for (auto& [known, sum] : pixels_[i])
        if (known == id) {
            sum += coverage;
            return;
        }
    pixels_[i].emplace_back(id, coverage);
}

void RankedCoverageMerge::ranks(size_t i, float* pairs) const {
    std::vector<std::pair<float, float>> ranked = pixels_[i];
    auto bits = [](float id) {
        uint32_t b;
        std::memcpy(&b, &id, sizeof b);
        return b;
    };
    std::sort(ranked.begin(), ranked.end(), [&](const auto& a, const auto& b) {
        return a.second != b.second ? a.second > b.second : bits(a.first) < bits(b.first);
    });
    for (size_t r = 0; r < size_t(kCryptomatteRanks); ++r) {
        const bool present = r < ranked.size();
        pairs[2 * r] = present ? ranked[r].first : 0.0f;
        pairs[2 * r + 1] = present ? ranked[r].second : 0.0f;
    }
}

std::string cryptomatteChannel(const std::string& layer, int rank, bool coverage) {
    static const char* const kChannels[2][2] = {{".R", ".G"}, {".B", ".A"}};
    return layer + (rank / 2 < 10 ? "0" : "") + std::to_string(rank / 2) + kChannels[rank % 2][coverage ? 1 : 0];
}

}  // namespace penumbra
