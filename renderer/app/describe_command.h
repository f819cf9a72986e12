// `penumbra --describe [TYPE]`: the scene format's tables in plain text, from the same tables the
// parser reads through (scene/param_spec.h), the AOVs (image/aov.h) and the --stats fields
// (app/stats_fields.h). `--describe-markdown` prints every table as the Markdown blocks that
// tools/scene_docs.py puts into scenes/README.md and README.md.
#pragma once

#include <string>

namespace penumbra {

// Prints to stdout; returns the exit status (2 for an unknown TYPE, with a message on stderr).
int describeCommand(const std::string& query);
int describeMarkdownCommand();

}  // namespace penumbra
