// Programs run through std::system with their output redirected into the test's scratch folder.
#include "process.hpp"

#include <sys/wait.h>

#include <cstdlib>

namespace cocotte::test_support {

std::string quote(const std::string& text) {
    std::string quoted = "'";
    for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

ProcessResult run_command(const std::string& command, const ScratchDir& scratch) {
    const std::string out = scratch / "stdout.txt";
    const std::string err = scratch / "stderr.txt";
    // Braces, so the redirections hold for a command line of several commands too.
    const std::string line = "{ " + command + "\n} >" + quote(out) + " 2>" + quote(err);
    const int status = std::system(line.c_str());
    ProcessResult result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = read_text(out);
    result.err = read_text(err);
    return result;
}

ProcessResult run_program(const std::string& program, const std::string& arguments,
                          const ScratchDir& scratch) {
    return run_command(quote(program) + " " + arguments, scratch);
}

bool have_command(const std::string& name) {
    return std::system(("command -v " + quote(name) + " >/dev/null 2>&1").c_str()) == 0;
}

}  // namespace cocotte::test_support
