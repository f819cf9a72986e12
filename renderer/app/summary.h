// The closing summary of a render (human-readable, on stderr) and the same numbers as JSON
// (for tools: --stats). Times in seconds, memory in bytes in JSON and MiB in the text.
#pragma once

#include <string>

#include "app/render_job.h"

namespace penumbra {

void printSummary(const JobStats& stats);
// One line for a scene that --check loaded.
void printCheckSummary(const JobStats& stats);
std::string statsJson(const JobStats& stats);

}  // namespace penumbra
