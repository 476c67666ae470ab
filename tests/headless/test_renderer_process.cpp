// `cocotte render` runs in the renderer program beside `cocotte`: the command line itself must
// not load OSMesa or LLVM, and says plainly when the renderer is not there.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_runner.hpp"

namespace cocotte::testing {
namespace {

TEST(RendererProcess, TheCommandLineLoadsNeitherOSMesaNorLLVM) {
    ScratchDir scratch;
    if (!test_support::have_command("ldd")) GTEST_SKIP() << "ldd is not installed (libc-bin)";
    const auto libraries = test_support::run_command("ldd " + quote(COCOTTE_CLI), scratch);
    ASSERT_EQ(libraries.exit_code, 0) << libraries.err;
    EXPECT_NE(libraries.out.find("libglpk"), std::string::npos) << libraries.out;
    EXPECT_EQ(libraries.out.find("libOSMesa"), std::string::npos) << libraries.out;
    EXPECT_EQ(libraries.out.find("libLLVM"), std::string::npos) << libraries.out;
    // The renderer beside it is the one that does.
    const std::filesystem::path renderer =
        std::filesystem::path(COCOTTE_CLI).parent_path() / "cocotte-render";
    const auto renderer_libraries =
        test_support::run_command("ldd " + quote(renderer.string()), scratch);
    ASSERT_EQ(renderer_libraries.exit_code, 0) << renderer_libraries.err;
    EXPECT_NE(renderer_libraries.out.find("libOSMesa"), std::string::npos);
}

TEST(RendererProcess, RenderAnswersAsOneCommand) {
    ScratchDir scratch;
    const auto help = run_cli("render --help", scratch);
    EXPECT_EQ(help.exit_code, 0) << help.err;
    EXPECT_NE(help.out.find("--projection"), std::string::npos) << help.out;
    EXPECT_NE(help.out.find("cocotte render"), std::string::npos) << help.out;
    const auto bad = run_cli("render --scene step --out frames --bogus", scratch);
    EXPECT_EQ(bad.exit_code, 2) << bad.err;
    EXPECT_NE(bad.err.find("--bogus"), std::string::npos) << bad.err;
    const auto listed = run_cli("--help", scratch);
    EXPECT_NE(listed.out.find("render"), std::string::npos) << listed.out;
}

TEST(RendererProcess, RenderWithoutTheRendererNamesWhereItLooked) {
    ScratchDir scratch;
    const std::filesystem::path alone = scratch.path() / "bin" / "cocotte";
    std::filesystem::create_directories(alone.parent_path());
    std::filesystem::copy_file(COCOTTE_CLI, alone);
    const auto result = test_support::run_program(
        alone.string(), "render --scene step --points 20 --out frames", scratch);
    EXPECT_EQ(result.exit_code, 1) << result.err;
    EXPECT_NE(result.err.find("cocotte render: error: the renderer " +
                              (alone.parent_path() / "cocotte-render").string() + " is missing"),
              std::string::npos)
        << result.err;
    EXPECT_FALSE(std::filesystem::exists(scratch.path() / "frames"));
    // The other commands do not need it.
    EXPECT_EQ(test_support::run_program(alone.string(), "scenes", scratch).exit_code, 0);
}

}  // namespace
}  // namespace cocotte::testing
