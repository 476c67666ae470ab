// tests/support itself: scratch folders are fresh and go away, and a command's exit code,
// stdout and stderr come back apart.
#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <string>

#include "../support/datasets.hpp"
#include "../support/process.hpp"
#include "../support/scratch.hpp"

namespace cocotte::test_support {
namespace {

namespace fs = std::filesystem;

TEST(ScratchDirTest, IsFreshPerObjectAndRemovedWithItsContents) {
    std::optional<ScratchDir> first;
    first.emplace("twice");
    const ScratchDir second("twice");
    EXPECT_TRUE(fs::is_directory(first->path()));
    EXPECT_NE(first->path(), second.path());
    EXPECT_TRUE(fs::is_empty(first->path()));
    const fs::path file = first->write("sub/file.txt", "text");
    EXPECT_EQ(read_text(file), "text");
    const fs::path gone = first->path();
    first.reset();
    EXPECT_FALSE(fs::exists(gone));
    EXPECT_TRUE(fs::exists(second.path()));
}

TEST(ScratchDirTest, IsNamedAfterTheRunningTest) {
    const ScratchDir scratch;
    EXPECT_NE(scratch.path().filename().string().find("ScratchDirTest-IsNamedAfterTheRunningTest"),
              std::string::npos)
        << scratch.path();
}

TEST(RunCommand, GivesTheExitCodeAndBothStreamsApart) {
    const ScratchDir scratch;
    const ProcessResult result = run_command("printf out; printf err >&2; exit 3", scratch);
    EXPECT_EQ(result.exit_code, 3);
    EXPECT_EQ(result.out, "out");
    EXPECT_EQ(result.err, "err");
}

TEST(RunCommand, QuotedWordsReachTheProgramUnchanged) {
    const ScratchDir scratch;
    const std::string word = "it's $HOME; `x` \"y\"";
    const ProcessResult result = run_program("printf", "%s " + quote(word), scratch);
    EXPECT_EQ(result.exit_code, 0) << result.err;
    EXPECT_EQ(result.out, word);
    EXPECT_TRUE(have_command("sh"));
    EXPECT_FALSE(have_command("cocotte-no-such-command"));
}

TEST(Datasets, TheStepExampleIsInTheAssets) {
    EXPECT_EQ(step_dataset().size(), 40u);
    EXPECT_NE(arm_data_missing_message().find(arm_file("")), std::string::npos);
}

}  // namespace
}  // namespace cocotte::test_support
