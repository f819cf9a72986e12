#include "app/progress.h"

#include <fmt/core.h>
#include <unistd.h>

#include <cstdio>

namespace penumbra {

ProgressReporter::ProgressReporter(const RenderProgress& progress, std::string label, bool enabled)
    : progress_(progress), label_(std::move(label)), terminal_(isatty(STDERR_FILENO)), start_(std::chrono::steady_clock::now()) {
    if (enabled) thread_ = std::thread([this] { run(); });
}

ProgressReporter::~ProgressReporter() { stop(); }

void ProgressReporter::stop() {
    if (!thread_.joinable()) return;
    done_ = true;
    thread_.join();
    draw(true);
}

void ProgressReporter::run() {
    while (!done_) {
        draw(false);
        std::this_thread::sleep_for(std::chrono::milliseconds(terminal_ ? 100 : 250));
    }
}

void ProgressReporter::draw(bool final) {
    const size_t total = progress_.tilesTotal.load(), done = progress_.tilesDone.load();
    if (total == 0) return;
    const double fraction = double(done) / double(total);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (terminal_) {
        constexpr int kWidth = 30;
        const int filled = int(fraction * kWidth);
        const std::string bar = std::string(size_t(filled), '#') + std::string(size_t(kWidth - filled), '.');
        const std::string eta = done > 0 ? fmt::format("{:.1f}s", elapsed * (1 - fraction) / fraction) : "?";
        fmt::print(stderr, "\r{} [{}] {}/{} tiles  {:.1f}s elapsed  ETA {}   ", label_, bar, done, total, elapsed, eta);
        if (final) fmt::print(stderr, "\n");
    } else {
        const int decile = int(fraction * 10);
        if (decile > lastDecile_) {
            lastDecile_ = decile;
            fmt::print(stderr, "{}: {:3d}% ({}/{} tiles, {:.1f}s)\n", label_, decile * 10, done, total, elapsed);
        }
    }
    std::fflush(stderr);
}

}  // namespace penumbra
