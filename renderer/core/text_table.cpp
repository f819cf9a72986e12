#include "core/text_table.h"

#include <algorithm>

namespace penumbra {

namespace {

std::string markdownCell(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '|') out += '\\';
        out += c;
    }
    return out;
}

// Display width of UTF-8 text: its code points (every character here is one column wide).
size_t columns(const std::string& text) {
    size_t n = 0;
    for (unsigned char c : text) n += (c & 0xC0) != 0x80;
    return n;
}

}  // namespace

std::string TextTable::markdown() const {
    auto line = [](const std::vector<std::string>& cells) {
        std::string out = "|";
        for (const std::string& c : cells) out += " " + markdownCell(c) + " |";
        return out + "\n";
    };
    std::string out = line(header) + "|";
    for (size_t i = 0; i < header.size(); ++i) out += "---|";
    out += "\n";
    for (const auto& row : rows) out += line(row);
    return out;
}

std::string TextTable::plain(int indent) const {
    std::vector<size_t> width(header.size(), 0);
    auto measure = [&](const std::vector<std::string>& cells) {
        for (size_t i = 0; i + 1 < cells.size() && i < width.size(); ++i) width[i] = std::max(width[i], columns(cells[i]));
    };
    measure(header);
    for (const auto& row : rows) measure(row);
    auto line = [&](const std::vector<std::string>& cells) {
        std::string out(size_t(indent), ' ');
        for (size_t i = 0; i < cells.size(); ++i) {
            out += cells[i];
            if (i + 1 < cells.size()) out += std::string(width[i] - columns(cells[i]) + 2, ' ');
        }
        return out + "\n";
    };
    std::string out = line(header);
    for (const auto& row : rows) out += line(row);
    return out;
}

}  // namespace penumbra
