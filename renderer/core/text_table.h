// A table of text for the documentation Penumbra prints (--describe) and generates (the key
// tables of scenes/README.md): as Markdown (pipes in cells escaped) or as plain text with
// aligned columns for a terminal.
#pragma once

#include <string>
#include <vector>

namespace penumbra {

struct TextTable {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;

    std::string markdown() const;
    std::string plain(int indent = 2) const;
};

}  // namespace penumbra
