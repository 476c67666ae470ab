// Runs the `cocotte` binary (COCOTTE_CLI, set by the suite) in a scratch folder and captures
// its exit code and output; the names the CLI suites use, over tests/support.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "../support/datasets.hpp"
#include "../support/process.hpp"
#include "../support/scratch.hpp"

namespace cocotte::testing {

using test_support::arm_data_present;
using test_support::arm_file;
using test_support::asset;
using test_support::quote;
using test_support::read_text;
using test_support::ScratchDir;
using test_support::write_text;
using CliResult = test_support::ProcessResult;

inline CliResult run_cli(const std::string& arguments, const ScratchDir& scratch) {
    return test_support::run_program(COCOTTE_CLI, arguments, scratch);
}

// The file `cocotte render` names the frame of `step` applied steps: step_000150.png.
inline std::string frame_name(std::size_t step) {
    std::string digits = std::to_string(step);
    if (digits.size() < 6) digits.insert(0, 6 - digits.size(), '0');
    return "step_" + digits + ".png";
}

// The frames `cocotte render` wrote into `folder` (step_NNNNNN.png, named by the step they
// show), in frame order while steps have six digits; frames.csv and anything else left out.
inline std::vector<std::filesystem::path> frames_in(const std::filesystem::path& folder) {
    std::vector<std::filesystem::path> frames;
    for (const std::filesystem::path& file : test_support::files_in(folder)) {
        const std::string name = file.filename().string();
        if (name.starts_with("step_") && name.ends_with(".png")) frames.push_back(file);
    }
    return frames;
}

}  // namespace cocotte::testing
