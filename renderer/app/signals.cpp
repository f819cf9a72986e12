#include "app/signals.h"

#include "core/interrupt.h"

namespace penumbra {

namespace {

extern "C" void onInterruptSignal(int signal) { requestInterrupt(signal); }

}  // namespace

InterruptHandlers::InterruptHandlers() {
    struct sigaction action {};
    action.sa_handler = onInterruptSignal;
    sigemptyset(&action.sa_mask);
    // SA_RESTART: a signal during a write or a read resumes it instead of failing it with EINTR.
    action.sa_flags = SA_RESTART;
    sigaction(SIGINT, &action, &previousInt_);
    sigaction(SIGTERM, &action, &previousTerm_);
    sigaction(SIGHUP, &action, &previousHup_);  // a closed terminal: stop as for SIGTERM
    // Threads inherit the mask of the thread that starts them: unblock here, before any worker exists.
    sigset_t both;
    sigemptyset(&both);
    sigaddset(&both, SIGINT);
    sigaddset(&both, SIGTERM);
    sigaddset(&both, SIGHUP);
    pthread_sigmask(SIG_UNBLOCK, &both, nullptr);
}

InterruptHandlers::~InterruptHandlers() {
    sigaction(SIGINT, &previousInt_, nullptr);
    sigaction(SIGTERM, &previousTerm_, nullptr);
    sigaction(SIGHUP, &previousHup_, nullptr);
}

const char* signalName(int signal) {
    switch (signal) {
        case SIGINT: return "SIGINT";
        case SIGTERM: return "SIGTERM";
        case SIGHUP: return "SIGHUP";
        default: return "a signal";
    }
}

}  // namespace penumbra
