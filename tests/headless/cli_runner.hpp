// Runs the `cocotte` binary in a scratch folder and captures its exit code and output.
#pragma once

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace cocotte::testing {

struct CliResult {
    int exit_code = -1;
    std::string out;
    std::string err;
};

// The files `cocotte render` wrote into `folder`, in frame order.
inline std::vector<std::filesystem::path> frames_in(const std::filesystem::path& folder) {
    std::vector<std::filesystem::path> frames;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        frames.push_back(entry.path());
    }
    std::sort(frames.begin(), frames.end());
    return frames;
}

inline std::string read_text(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

inline void write_text(const std::filesystem::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

inline std::string quote(const std::string& text) {
    std::string quoted = "'";
    for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

// A fresh folder per test, removed afterwards.
class ScratchDir {
  public:
    explicit ScratchDir(const std::string& name)
        : path_(std::filesystem::temp_directory_path() /
                ("cocotte-test-" + name + "-" + std::to_string(::getpid()))) {
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~ScratchDir() { std::filesystem::remove_all(path_); }
    const std::filesystem::path& path() const { return path_; }
    std::string operator/(const std::string& name) const { return (path_ / name).string(); }

  private:
    std::filesystem::path path_;
};

inline CliResult run_cli(const std::string& arguments, const ScratchDir& scratch) {
    const std::string out = scratch / "stdout.txt";
    const std::string err = scratch / "stderr.txt";
    const std::string command =
        quote(COCOTTE_CLI) + " " + arguments + " >" + quote(out) + " 2>" + quote(err);
    const int status = std::system(command.c_str());
    CliResult result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = read_text(out);
    result.err = read_text(err);
    return result;
}

inline std::string asset(const std::string& relative) {
    return std::string(COCOTTE_ASSETS_DIR) + "/" + relative;
}

inline std::string arm_file(const std::string& name) {
    return std::string(COCOTTE_SHARED_DIR) + "/datasets/arm-2016/" + name;
}

inline bool arm_data_present() {
    return std::filesystem::exists(arm_file("training.csv"));
}

}  // namespace cocotte::testing
