#include "interrupt.hpp"

namespace cocotte::cli {

namespace {

std::atomic<bool> interrupt_flag{false};
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");

}  // namespace

}  // namespace cocotte::cli

// A C-linkage name is global even in a namespace: one for the program.
extern "C" void cocotte_on_interrupt(int) {
    cocotte::cli::interrupt_flag.store(true);
}

namespace cocotte::cli {

InterruptGuard::InterruptGuard() {
    interrupt_flag.store(false);
    struct sigaction action {};
    action.sa_handler = cocotte_on_interrupt;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &previous_);
}

InterruptGuard::~InterruptGuard() {
    sigaction(SIGINT, &previous_, nullptr);
}

const std::atomic<bool>& InterruptGuard::flag() {
    return interrupt_flag;
}

}  // namespace cocotte::cli
