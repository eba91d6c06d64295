#pragma once

namespace glint {

// While alive, Ctrl-C (SIGINT) and kill (SIGTERM) only ask the render to stop: a progressive
// render finishes its pass, saves its checkpoint and exits. A second signal ends the process at
// once, as it would without the guard.
class InterruptGuard {
  public:
    InterruptGuard();
    ~InterruptGuard();
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;

    static bool requested();
};

}  // namespace glint
