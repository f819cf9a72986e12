// The text of a scene file made ready for the reader (json_document.cpp): checked and copied
// for RapidJSON's in-situ parse, which writes into its copy, while the text itself stays as it
// is, for the lines and columns of messages and for elements read again (the copy saves the
// parse more than twice its cost).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

namespace penumbra {

// RapidJSON's SSE2 scans read the aligned 16 bytes around the terminating NUL: zeros past it
// keep those reads inside the copy.
constexpr size_t kInsituPadding = 32;

// A copy of `text` followed by kInsituPadding zero bytes. Throws SceneError at the first NUL
// byte of the text (RapidJSON takes one for the end: whatever followed it would be ignored
// unread; JSON text never contains one, inside strings it is written \u0000), else at the
// first byte that is not well-formed UTF-8 (core/utf8.h).
std::unique_ptr<char[]> checkedInsituCopy(std::string_view text, const std::string& file);

// "file:line:column" of byte `offset` of `text`.
std::string filePosition(const std::string& file, std::string_view text, size_t offset);

}  // namespace penumbra
