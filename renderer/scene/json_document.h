// Reading a scene file's JSON (comments allowed) in one pass, without a tree of the whole file:
// the top-level sections become small trees (json_node.h), and each element of "objects" is
// built on its own, handed to the handler and dropped — so a file of a million objects needs
// the memory of one of them, plus its text. The command line's "key.path=value" overrides
// (--set) are applied to the trees before the handler sees them.
//
// The handler gets sections(top) once, with every top-level key ("objects", when present, as an
// empty array), then object(element) for each element in order. That order needs "objects" to
// come after every other top-level key, as files usually write it (tools/make_scene.py does);
// when a key follows "objects", the reader tells the caller to read again with `buffered`, which
// keeps only where each element is in the text and builds it after the whole file is read.
//
// Syntax errors throw SceneError at "file:line:column"; so does nesting deeper than kMaxDepth,
// a duplicate key, a number beyond a double's range and invalid UTF-8.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "scene/json_reader.h"

namespace penumbra {

class SceneJsonHandler {
  public:
    virtual void sections(const JsonValue& top) = 0;
    virtual void object(const JsonValue& element) = 0;

  protected:
    ~SceneJsonHandler() = default;
};

// Thrown by readSceneJson when a top-level key follows "objects": read again, buffered.
struct ReadBuffered {};

constexpr int kMaxJsonDepth = 64;

// `text` must stay alive and unchanged while the handler runs (errors quote positions in it).
void readSceneJson(std::string_view text, const std::string& file, const std::vector<std::string>& overrides,
                   bool buffered, SceneJsonHandler& handler);

}  // namespace penumbra
