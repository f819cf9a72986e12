// Error types. Every failure a user can cause is an `Error` with a message that says where
// (file, line:column or key path) and what is allowed; the app prints it and moves on to the
// next scene. Invariant violations inside the renderer are bugs, not Errors.
#pragma once

#include <stdexcept>
#include <string>

namespace penumbra {

// A user's string as quoted in a message: itself when short, else its start and its length,
// so that an error about a 100 MB key or path stays one readable line.
inline std::string excerpt(const std::string& text, size_t maxLength = 60) {
    if (text.size() <= maxLength) return text;
    size_t cut = maxLength - 20;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;  // not inside a UTF-8 character
    return text.substr(0, cut) + "…(" + std::to_string(text.size()) + " bytes)";
}

class Error : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// A problem in a scene description: `where` is "file:line:column" or "file: /json/pointer".
class SceneError : public Error {
  public:
    SceneError(const std::string& where, const std::string& what) : Error(where + ": " + what) {}
};

}  // namespace penumbra
