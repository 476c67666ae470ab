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
