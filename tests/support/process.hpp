// Running a program from a test: its exit code, stdout and stderr, captured through files.
#pragma once

#include <string>

#include "scratch.hpp"

namespace cocotte::test_support {

struct ProcessResult {
    int exit_code = -1;  // -1 when the program did not exit normally (a signal)
    std::string out;
    std::string err;
};

// `text` as one single-quoted shell word.
std::string quote(const std::string& text);

// Runs the shell command line `command` (already quoted as needed; it may start with
// environment settings or a wrapper such as xvfb-run), its output kept in `scratch`.
ProcessResult run_command(const std::string& command, const ScratchDir& scratch);

// Runs the program at `program` with `arguments` (shell words, already quoted as needed).
ProcessResult run_program(const std::string& program, const std::string& arguments,
                          const ScratchDir& scratch);

// Whether `name` is a command on the PATH (e.g. "xvfb-run").
bool have_command(const std::string& name);

// The studio's window tests run under xvfb-run, on a screen larger than their windows; -a
// picks a free display number.
inline constexpr const char* kXvfbRun = "xvfb-run -a -s '-screen 0 1400x900x24'";
inline constexpr const char* kXvfbMissing =
    "xvfb-run is not installed (apt-get install xvfb xauth)";

}  // namespace cocotte::test_support

// Skips the running test when xvfb-run, which gives the studio a display, is absent.
#define COCOTTE_SKIP_WITHOUT_XVFB()                                \
    do {                                                           \
        if (!::cocotte::test_support::have_command("xvfb-run"))    \
            GTEST_SKIP() << ::cocotte::test_support::kXvfbMissing; \
    } while (false)

namespace cocotte::test_support {}  // namespace cocotte::test_support
