// Test support: the penumbra binary as a child process — run to the end, or started in the
// background (optionally with SIGINT ignored, as a shell starts a background job), signalled
// and waited for with a time limit.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace penumbra::test {

// Runs PENUMBRA_BINARY with `args` (one shell word each, quoted for the shell), stdout and
// stderr to the files given; returns the exit status.
int runPenumbra(const std::vector<std::string>& args, const std::string& stdoutFile, const std::string& stderrFile);

// Starts it without waiting; with ignoreSigint, through `sh -c "trap '' INT; exec …"`, so the
// process starts with SIGINT ignored. Returns the child's pid.
pid_t startPenumbra(const std::vector<std::string>& args, const std::string& stderrFile, bool ignoreSigint = false);

// Waits up to `seconds` for the child; returns its exit status, 128 + signal if a signal
// ended it, or -1 (after killing it) if it did not end in time.
int waitFor(pid_t pid, double seconds);

// Waits up to `seconds` until `file` contains `text` at least `times` times; whether it did.
bool waitForText(const std::string& file, const std::string& text, double seconds, int times = 1);

std::string readText(const std::string& file);

}  // namespace penumbra::test
