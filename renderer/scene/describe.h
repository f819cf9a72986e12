// The scene format described from its parameter tables (param_spec.h): for `penumbra
// --describe` and for the generated key tables of scenes/README.md. A table's id is
// "<category>/<name>" ("object/cone", "section/render.adaptive").
#pragma once

#include <string>
#include <vector>

#include "core/text_table.h"
#include "scene/param_spec.h"

namespace penumbra {

std::string typeId(const TypeSpec& spec);
// The key table of a type (typed entries start with their "type" row), and its notes.
TextTable keyTable(const TypeSpec& spec, bool markdown);
// Every type, one line each, grouped by category.
std::string typeList();
// The tables whose name or id is `query` ("cone" matches the object; "quad" the object and
// the light); empty when none.
std::vector<const TypeSpec*> findTypes(const std::string& query);

}  // namespace penumbra
