// Ctrl-C for the long commands (sweep, explore): the finished work stays on disk.
#pragma once

#include <atomic>
#include <csignal>

namespace cocotte::cli {

// While it lives, SIGINT sets flag() instead of ending the process: the command polls it, stops
// its learners and keeps what is finished. The previous handler comes back after.
class InterruptGuard {
  public:
    InterruptGuard();
    ~InterruptGuard();
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;

    // One flag for the process: a signal handler can reach nothing else.
    static const std::atomic<bool>& flag();
    static bool interrupted() { return flag().load(); }

  private:
    struct sigaction previous_ {};
};

}  // namespace cocotte::cli
