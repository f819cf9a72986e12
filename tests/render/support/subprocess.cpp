#include "support/subprocess.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

extern char** environ;

namespace penumbra::test {

namespace {

std::string quoted(const std::string& word) {
    std::string out = "'";
    for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

std::string commandLine(const std::vector<std::string>& args) {
    std::string cmd = quoted(PENUMBRA_BINARY);
    for (const std::string& a : args) cmd += " " + quoted(a);
    return cmd;
}

}  // namespace

int runPenumbra(const std::vector<std::string>& args, const std::string& stdoutFile, const std::string& stderrFile) {
    const int raw = std::system((commandLine(args) + " >" + quoted(stdoutFile) + " 2>" + quoted(stderrFile)).c_str());
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
}

pid_t startPenumbra(const std::vector<std::string>& args, const std::string& stderrFile, bool ignoreSigint) {
    const std::string script = std::string(ignoreSigint ? "trap '' INT; " : "") + "exec " + commandLine(args) +
                               " >/dev/null 2>" + quoted(stderrFile);
    const char* argv[] = {"/bin/sh", "-c", script.c_str(), nullptr};
    pid_t pid = -1;
    if (posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ) != 0) return -1;
    return pid;
}

int waitFor(pid_t pid, double seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    for (;;) {
        int status = 0;
        if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        if (std::chrono::steady_clock::now() > deadline) {
            kill(pid, SIGKILL);
            waitpid(pid, &status, 0);
            return -1;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
}

bool waitForText(const std::string& file, const std::string& text, double seconds, int times) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < deadline) {
        const std::string content = readText(file);
        int found = 0;
        for (size_t at = content.find(text); at != std::string::npos && found < times; at = content.find(text, at + 1)) ++found;
        if (found >= times) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
}

std::string readText(const std::string& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace penumbra::test
