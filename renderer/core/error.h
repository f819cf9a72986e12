// Error types. Every failure a user can cause is an `Error` with a message that says where
// (file, line:column or key path) and what is allowed; the app prints it and moves on to the
// next scene. Invariant violations inside the renderer are bugs, not Errors.
#pragma once

#include <stdexcept>
#include <string>

namespace penumbra {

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
