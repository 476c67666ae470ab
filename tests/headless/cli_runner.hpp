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

// The files `cocotte render` wrote into `folder`, in frame order.
inline std::vector<std::filesystem::path> frames_in(const std::filesystem::path& folder) {
    return test_support::files_in(folder);
}

}  // namespace cocotte::testing
