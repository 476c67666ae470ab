#include "renderer_process.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <vector>

extern char** environ;

namespace cocotte::cli {

namespace fs = std::filesystem;

fs::path renderer_program() {
    std::error_code error;
    const fs::path self = fs::read_symlink("/proc/self/exe", error);
    if (error) {
        throw std::runtime_error("cannot find the renderer " + std::string(kRendererProgram) +
                                 ": /proc/self/exe: " + error.message());
    }
    const fs::path program = self.parent_path() / kRendererProgram;
    if (::access(program.c_str(), X_OK) != 0) {
        throw std::runtime_error("the renderer " + program.string() +
                                 " is missing or not executable (" + std::strerror(errno) +
                                 "): it is built and installed beside " + self.string());
    }
    return program;
}

void exec_renderer(int argc, char** argv) {
    const fs::path program = renderer_program();
    std::vector<char*> arguments(argv, argv + argc);
    arguments.push_back(nullptr);
    ::execv(program.c_str(), arguments.data());
    throw std::runtime_error("cannot start the renderer " + program.string() + ": " +
                             std::strerror(errno));
}

void draw_curves_png(const fs::path& runs_file, const fs::path& png, const std::string& size,
                     const std::string& x_label) {
    const std::string program = renderer_program().string();
    std::vector<std::string> words = {program,  "curves", "--runs", runs_file.string(),
                                      "--size", size,     "--out",  png.string()};
    if (!x_label.empty()) {
        words.push_back("--x-label");
        words.push_back(x_label);
    }
    std::vector<char*> arguments;
    for (std::string& word : words) arguments.push_back(word.data());
    arguments.push_back(nullptr);
    pid_t child = 0;
    const int started =
        ::posix_spawn(&child, program.c_str(), nullptr, nullptr, arguments.data(), environ);
    if (started != 0) {
        throw std::runtime_error("cannot start the renderer " + program + " to draw " +
                                 png.string() + ": " + std::strerror(started));
    }
    int status = 0;
    while (::waitpid(child, &status, 0) < 0) {
        if (errno != EINTR) {
            throw std::runtime_error("lost the renderer drawing " + png.string() + ": " +
                                     std::strerror(errno));
        }
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        throw std::runtime_error(
            "the renderer did not draw " + png.string() +
            (WIFEXITED(status) ? " (exit " + std::to_string(WEXITSTATUS(status)) + ")"
                               : " (killed by signal " + std::to_string(WTERMSIG(status)) + ")"));
    }
}

}  // namespace cocotte::cli
