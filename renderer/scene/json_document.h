// JsonDocument: one scene file's JSON text, parsed (comments allowed), with the command line's
// "key.path=value" overrides applied. Syntax errors throw SceneError at "file:line:column";
// values are reached through root() (json_reader.h). Owns every node its JsonValues refer to.
#pragma once

#include <memory>
#include <string>

#include "scene/json_reader.h"

namespace penumbra {

class JsonDocument {
  public:
    JsonDocument(const std::string& text, std::string file);
    ~JsonDocument();
    JsonDocument(const JsonDocument&) = delete;
    JsonDocument& operator=(const JsonDocument&) = delete;

    // `assignment` is "key.path=value" as given to --set: value is parsed as JSON when it is
    // valid JSON, else taken as a string; array elements are addressed by index.
    void applyOverride(const std::string& assignment);
    JsonValue root() const;
    const std::string& file() const { return file_; }

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    std::string file_;
};

}  // namespace penumbra
