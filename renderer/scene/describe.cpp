#include "scene/describe.h"

#include "scene/registry.h"

namespace penumbra {

std::string typeId(const TypeSpec& spec) { return spec.category + "/" + spec.name; }

TextTable keyTable(const TypeSpec& spec, bool markdown) {
    auto code = [&](const std::string& s) { return markdown ? "`" + s + "`" : s; };
    TextTable table{{"key", "type", "default", "meaning"}, {}};
    if (spec.category != "section" && spec.category != "texture")
        table.rows.push_back({code("type"), code("\"" + spec.name + "\""), markdown ? "**required**" : "required", spec.summary});
    for (const Param& p : spec.params) {
        std::string def = p.defaultDescription();
        if (!markdown && def == "**required**") def = "required";
        table.rows.push_back({code(p.key), p.typeDescription(), def, p.meaning});
    }
    return table;
}

std::string typeList() {
    std::string out, category;
    for (const TypeSpec* spec : allTypeSpecs()) {
        if (spec->category != category) {
            category = spec->category;
            out += (out.empty() ? "" : "\n") + category + "s:\n";
        }
        out += "  " + spec->name + std::string(spec->name.size() < 22 ? 22 - spec->name.size() : 1, ' ') + spec->summary + "\n";
    }
    return out;
}

std::vector<const TypeSpec*> findTypes(const std::string& query) {
    std::vector<const TypeSpec*> found;
    for (const TypeSpec* spec : allTypeSpecs())
        if (spec->name == query || typeId(*spec) == query) found.push_back(spec);
    return found;
}

}  // namespace penumbra
