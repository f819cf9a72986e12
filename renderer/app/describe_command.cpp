#include "app/describe_command.h"

#include <fmt/core.h>

#include <cstdio>

#include "app/stats_fields.h"
#include "core/text_table.h"
#include "image/aov.h"
#include "scene/describe.h"
#include "scene/json_reader.h"
#include "scene/registry.h"

namespace penumbra {

namespace {

TextTable aovTableText(bool markdown) {
    TextTable t{{"AOV", "channels", "type", "spp parts merged as", "content"}, {}};
    for (const AovInfo& a : aovTable()) {
        std::string channels;
        for (size_t c = 0; c < a.channels.size(); ++c)
            channels += (channels.empty() ? "" : ",") + aovChannelName(a, c, "<group>");
        t.rows.push_back({markdown ? "`" + std::string(a.name) + "`" : a.name, markdown ? "`" + channels + "`" : channels,
                          a.type == ChannelType::Float ? "float" : "half", partsMergeName(a.partsMerge), a.meaning});
    }
    return t;
}

TextTable statsTableText(bool markdown) {
    TextTable t{{"field", "unit", "meaning"}, {}};
    for (const StatsField& f : statsFields())
        t.rows.push_back({markdown ? "`" + std::string(f.path) + "`" : f.path, f.unit, f.meaning});
    return t;
}

}  // namespace

int describeCommand(const std::string& query) {
    if (query.empty()) {
        fmt::print("{}\nalso: aovs (the EXR's extra channels), stats (the --stats fields)\n"
                   "penumbra --describe TYPE prints one table, e.g. --describe cone, --describe render.adaptive\n",
                   typeList());
        return 0;
    }
    if (query == "aovs") {
        fmt::print("AOVs (output.aovs, --aovs):\n{}", aovTableText(false).plain());
        return 0;
    }
    if (query == "stats") {
        fmt::print("--stats fields:\n{}", statsTableText(false).plain());
        return 0;
    }
    const std::vector<const TypeSpec*> found = findTypes(query);
    if (found.empty()) {
        std::vector<std::string> names = {"aovs", "stats"};
        for (const TypeSpec* spec : allTypeSpecs()) names.push_back(spec->name);
        fmt::print(stderr, "penumbra: --describe: no type \"{}\"{}; `penumbra --describe` lists them\n", query,
                   didYouMean(query, names));
        return 2;
    }
    for (size_t i = 0; i < found.size(); ++i) {
        const TypeSpec& spec = *found[i];
        fmt::print("{}{} ({}): {}\n{}", i ? "\n" : "", spec.name, spec.category, spec.summary,
                   keyTable(spec, false).plain());
        if (!spec.notes.empty()) fmt::print("  {}\n", spec.notes);
    }
    return 0;
}

int describeMarkdownCommand() {
    auto block = [](const std::string& id, const std::string& body) {
        fmt::print("<!-- BEGIN GENERATED {} (penumbra --describe-markdown; tools/scene_docs.py) -->\n{}<!-- END GENERATED {} -->\n",
                   id, body, id);
    };
    for (const TypeSpec* spec : allTypeSpecs()) {
        std::string body = keyTable(*spec, true).markdown();
        if (!spec->notes.empty()) body += "\n" + spec->notes + "\n";
        block(typeId(*spec), body);
    }
    block("aovs", aovTableText(true).markdown());
    block("stats", statsTableText(true).markdown());
    return 0;
}

}  // namespace penumbra
