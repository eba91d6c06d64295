#include "app/interrupt.h"

#include <atomic>
#include <csignal>

namespace glint {

namespace {

std::atomic<bool> g_requested{false};

extern "C" void on_signal(int signal) {
    g_requested.store(true);
    std::signal(signal, SIG_DFL);  // the next one is not caught
}

}  // namespace

InterruptGuard::InterruptGuard() {
    g_requested.store(false);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
}

InterruptGuard::~InterruptGuard() {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
}

bool InterruptGuard::requested() { return g_requested.load(); }

}  // namespace glint
