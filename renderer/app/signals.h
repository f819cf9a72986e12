// SIGINT, SIGTERM and SIGHUP as requests to stop and save (core/interrupt.h): while an
// InterruptHandlers lives, each of them sets the interrupt request instead of ending the
// process; the render then stops handing out tiles, finishes or abandons those running, and
// the job writes the partial EXR and a checkpoint (app/render_job.cpp). The handlers are
// installed even where the process inherited SIGINT ignored (a shell starts background jobs
// so), and the signals are unblocked, since a render that cannot be stopped and saved is worse
// than one that can. Further signals after the first change nothing. The previous dispositions
// come back when it is destroyed.
#pragma once

#include <signal.h>

namespace penumbra {

class InterruptHandlers {
  public:
    InterruptHandlers();
    ~InterruptHandlers();
    InterruptHandlers(const InterruptHandlers&) = delete;
    InterruptHandlers& operator=(const InterruptHandlers&) = delete;

  private:
    struct sigaction previousInt_, previousTerm_, previousHup_;
};

// "SIGINT", "SIGTERM", "SIGHUP", or "a signal".
const char* signalName(int signal);

}  // namespace penumbra
