// Parsing `cocotte-studio --script` files: frames, commands, and errors that name the line.
#include <gtest/gtest.h>

#include <stdexcept>

#include "script.hpp"

namespace cocotte::studio {
namespace {

std::string error_of(const std::string& text) {
    try {
        parse_script(text, "s.txt");
    } catch (const std::invalid_argument& error) {
        return error.what();
    }
    return "no error";
}

TEST(Script, EventsComeInFrameOrder) {
    const Script script = parse_script(
        "# a comment\n"
        "5 screenshot end.png\n"
        "\n"
        "1 key End   # trailing comment\n"
        "3 click 400 300\n"
        "3 move 10 20\n"
        "5 state\n"
        "6 quit\n",
        "s.txt");
    ASSERT_EQ(script.events.size(), 6u);
    EXPECT_EQ(script.events[0].kind, ScriptEvent::Kind::key);
    EXPECT_EQ(script.events[0].text, "End");
    EXPECT_EQ(script.events[0].line, 4);
    const auto three = script.at(3);
    ASSERT_EQ(three.size(), 2u);
    EXPECT_EQ(three[0]->kind, ScriptEvent::Kind::click);
    EXPECT_EQ(three[0]->at.x, 400.0f);
    EXPECT_EQ(three[0]->at.y, 300.0f);
    EXPECT_EQ(three[1]->kind, ScriptEvent::Kind::move);
    const auto five = script.at(5);
    ASSERT_EQ(five.size(), 2u);
    EXPECT_EQ(five[0]->kind, ScriptEvent::Kind::screenshot);
    EXPECT_EQ(five[0]->text, "end.png");
    EXPECT_EQ(five[1]->kind, ScriptEvent::Kind::state);
    EXPECT_EQ(script.at(6).front()->kind, ScriptEvent::Kind::quit);
    EXPECT_TRUE(script.at(2).empty());
}

TEST(Script, EveryBoundKeyHasAName) {
    std::string text;
    for (const auto& name : script_key_names()) text += "1 key " + name + "\n";
    EXPECT_EQ(parse_script(text, "s.txt").events.size(), 10u) << "Escape unpins";
}

// `learner` sets the panel's options with `cocotte learn`'s flags, over what the panel holds;
// a flag or value the command line refuses is refused at load, naming the line.
TEST(Script, LearnerLinesSetThePanelsOptionsAsTheCommandLine) {
    const Script script = parse_script(
        "1 learner --mode cocotte-plus --plus-passes until-stable\n"
        "1 learner --batches-every 2\n"
        "2 learn\n",
        "s.txt");
    ASSERT_EQ(script.events.size(), 3u);
    EXPECT_EQ(script.events[0].kind, ScriptEvent::Kind::learner);
    EXPECT_EQ(script.at(2).front()->kind, ScriptEvent::Kind::learn);
    LearnOptions panel;
    panel.trees = 7;
    for (const ScriptEvent* event : script.at(1)) panel = learner_flags(event->flags, panel);
    EXPECT_EQ(panel.mode, LearnMode::cocotte_plus);
    EXPECT_EQ(panel.plus_passes, PlusPasses::until_stable);
    EXPECT_EQ(panel.batches.every, 2u);
    EXPECT_EQ(panel.trees, 7);  // what the panel held stays
    EXPECT_EQ(error_of("1 state\n3 learner --mode cocotte-pro\n"),
              "s.txt line 2: learner: --mode must be cocotte or cocotte-plus, got 'cocotte-pro'");
    EXPECT_NE(error_of("1 learner --batchs 2\n").find("did you mean --batches"), std::string::npos)
        << error_of("1 learner --batchs 2\n");
    EXPECT_NE(error_of("1 learner\n").find("FRAME learner FLAGS"), std::string::npos);
    EXPECT_NE(error_of("1 learn now\n").find("FRAME learn"), std::string::npos);
}

TEST(Script, BoxesAndDropAreCommands) {
    const Script script = parse_script(
        "2 boxes\n"
        "1 drop ../shared/datasets/arm-2016/training.csv structure.txt\n",
        "s.txt");
    ASSERT_EQ(script.events.size(), 2u);
    EXPECT_EQ(script.events[0].kind, ScriptEvent::Kind::drop);
    EXPECT_EQ(
        script.events[0].files,
        (std::vector<std::string>{"../shared/datasets/arm-2016/training.csv", "structure.txt"}));
    EXPECT_EQ(script.events[1].kind, ScriptEvent::Kind::boxes);
    EXPECT_NE(error_of("1 drop").find("expected 'FRAME drop FILE...'"), std::string::npos);
    EXPECT_NE(error_of("1 boxes all").find("expected 'FRAME boxes'"), std::string::npos);
}

TEST(Script, ErrorsNameTheFileLineAndProblem) {
    EXPECT_NE(error_of("0 key End").find("s.txt line 1: a line starts with a frame number"),
              std::string::npos);
    EXPECT_NE(error_of("\nx key End").find("line 2"), std::string::npos);
    EXPECT_NE(error_of("1 key Enter").find("unknown key 'Enter' (keys: Space, Left"),
              std::string::npos)
        << error_of("1 key Enter");
    EXPECT_NE(error_of("1 click 3").find("expected 'FRAME click X Y'"), std::string::npos);
    EXPECT_NE(error_of("1 move -1 4").find("whole pixels"), std::string::npos);
    EXPECT_NE(error_of("1 jump").find("unknown command 'jump'"), std::string::npos);
    EXPECT_NE(error_of("1").find("needs a command"), std::string::npos);
    EXPECT_NE(error_of("1 quit now").find("expected 'FRAME quit'"), std::string::npos);
}

TEST(Script, AMissingFileIsNamed) {
    try {
        load_script("/no/such/script.txt");
        FAIL() << "no error";
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find("/no/such/script.txt"), std::string::npos);
    }
}

}  // namespace
}  // namespace cocotte::studio
