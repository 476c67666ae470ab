// The usage messages both programs share: the closest valid name, and the message and exit
// code for a parser's error, tried on a small parser shaped like `cocotte`'s.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <cocotte/run/usage.hpp>
#include <memory>
#include <string>
#include <vector>

namespace cocotte::run {
namespace {

const std::vector<std::string> kLearnWords = {"--help", "-h",      "--data",  "--structure",
                                              "-o",     "--trace", "--trees", "--stats"};

TEST(ClosestName, SuggestsTheNameOneTypoAway) {
    EXPECT_EQ(closest_name("--trac", kLearnWords), "--trace");
    EXPECT_EQ(closest_name("--stast", kLearnWords), "--stats");
    EXPECT_EQ(closest_name("lern", {"learn", "predict", "evaluate"}), "learn");
}

TEST(ClosestName, SuggestsTheValidNameAWordLengthensOrAbbreviates) {
    EXPECT_EQ(closest_name("--data-file", kLearnWords), "--data");
    EXPECT_EQ(closest_name("--struct", kLearnWords), "--structure");
}

TEST(ClosestName, SuggestsNothingForAFarWordOrALoneLetter) {
    EXPECT_EQ(closest_name("--frobnicate", kLearnWords), std::nullopt);
    EXPECT_EQ(closest_name("-x", kLearnWords), std::nullopt);
    EXPECT_EQ(closest_name("--", kLearnWords), std::nullopt);
    EXPECT_EQ(closest_name("", kLearnWords), std::nullopt);
    EXPECT_EQ(closest_name("--tr", kLearnWords), std::nullopt) << "too short to abbreviate";
}

TEST(ClosestName, TiesGoToTheEarlierCandidate) {
    EXPECT_EQ(closest_name("--dat", {"--data", "--date"}), "--data");
    EXPECT_EQ(closest_name("--dat", {"--date", "--data"}), "--date");
}

TEST(UnknownNameMessage, ListsTheKnownNamesAndSuggestsTheClosest) {
    EXPECT_EQ(unknown_name_message("scene", "stpe", {"step", "pusher-table"}),
              "unknown scene 'stpe' (known scenes: step, pusher-table; did you mean step?)");
    EXPECT_EQ(unknown_name_message("layout", "x", {"studio", "data"}),
              "unknown layout 'x' (known layouts: studio, data)");
}

// A parser with `cocotte`'s shape: one required subcommand, `learn` with a required --data.
class UsageMessage : public ::testing::Test {
  protected:
    UsageMessage() {
        app_.require_subcommand(1);
        CLI::App* learn = app_.add_subcommand("learn", "learn");
        learn->add_option("--data", data_)->required();
        learn->add_option("--trace", trace_);
        learn->add_option("-o", out_);
        app_.add_subcommand("predict", "predict");
    }

    // The message for `line`, which must fail to parse; "" when it parses.
    std::string message_for(const std::string& line) {
        try {
            app_.parse(line, false);
        } catch (const CLI::ParseError& error) {
            exit_code_ = report_parse_error(app_, error);
            return usage_message(app_, error);
        }
        return "";
    }

    CLI::App app_{"test program", "prog"};
    std::string data_;
    std::string trace_;
    std::string out_;
    int exit_code_ = -1;
};

TEST_F(UsageMessage, NamesAnUnknownSubcommandAndTheClosestOne) {
    const std::string message = message_for("lern --data x");
    EXPECT_EQ(message, "unknown subcommand 'lern' (did you mean learn?)");
    EXPECT_EQ(exit_code_, kExitUsage);
    EXPECT_EQ(command_name(app_), "prog");
}

TEST_F(UsageMessage, NamesAnUnknownFlagInsteadOfTheMissingRequiredOne) {
    const std::string message = message_for("learn --data-file x");
    EXPECT_EQ(message, "unknown option '--data-file' (did you mean --data?)");
    EXPECT_EQ(exit_code_, kExitUsage);
    EXPECT_EQ(command_name(app_), "prog learn");
}

TEST_F(UsageMessage, NamesOnlyTheFlagsNotTheirValues) {
    const std::string message = message_for("learn --data d --trac t.json --bogus=3");
    EXPECT_TRUE(message.starts_with("unknown options '")) << message;
    EXPECT_NE(message.find("'--trac'"), std::string::npos) << message;
    EXPECT_NE(message.find("'--bogus=3'"), std::string::npos) << message;
    EXPECT_EQ(message.find("t.json"), std::string::npos) << message;
    EXPECT_TRUE(message.ends_with(" (did you mean --trace?)")) << message;
}

TEST_F(UsageMessage, NamesAStrayArgument) {
    EXPECT_EQ(message_for("learn --data d stray"), "unexpected argument 'stray'");
}

TEST_F(UsageMessage, KeepsCliElevensMessageWhenNoWordIsUnknown) {
    EXPECT_EQ(message_for("learn -o out"), "--data is required");
    EXPECT_EQ(message_for(""), "A subcommand is required");
    EXPECT_EQ(exit_code_, kExitUsage);
}

TEST_F(UsageMessage, HelpIsNotAnError) {
    testing::internal::CaptureStdout();
    message_for("learn --help");
    const std::string help = testing::internal::GetCapturedStdout();
    EXPECT_EQ(exit_code_, 0);
    EXPECT_NE(help.find("--trace"), std::string::npos) << help;
}

}  // namespace
}  // namespace cocotte::run
