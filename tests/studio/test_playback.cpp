// Playback state: stepping, seeking, playing at a speed and stopping at the end.
#include <gtest/gtest.h>

#include <cmath>

#include "playback.hpp"

namespace cocotte::studio {
namespace {

// The replay's clock runs at the replay speed; a change of speed neither jumps nor restarts it.
TEST(ReplayClock, RunsAtTheReplaySpeedAndRestartsOnANewExperiment) {
    ReplayClock clock;
    EXPECT_EQ(clock.seconds(), 0.0);
    for (int frame = 0; frame < 60; ++frame) clock.update(1.0 / 60, 0.5);
    EXPECT_NEAR(clock.seconds(), 0.5, 1e-9) << "a second of frames at 0.5x";
    for (int frame = 0; frame < 30; ++frame) clock.update(1.0 / 60, 2.0);
    EXPECT_NEAR(clock.seconds(), 1.5, 1e-9) << "then half a second at 2x";
    clock.restart();
    EXPECT_EQ(clock.seconds(), 0.0);
}

TEST(Playback, StartsPausedAtStepZero) {
    Playback p;
    p.reset(10);
    EXPECT_EQ(p.step(), 0u);
    EXPECT_EQ(p.steps(), 10u);
    EXPECT_FALSE(p.playing());
    p.update(100.0);
    EXPECT_EQ(p.step(), 0u);
}

TEST(Playback, StepsAndSeeksWithinTheTimeline) {
    Playback p;
    p.reset(3);
    p.step_back();
    EXPECT_EQ(p.step(), 0u);
    p.step_forward();
    p.step_forward();
    p.step_forward();
    p.step_forward();
    EXPECT_EQ(p.step(), 3u);
    EXPECT_TRUE(p.at_end());
    p.first();
    EXPECT_EQ(p.step(), 0u);
    p.last();
    EXPECT_EQ(p.step(), 3u);
    p.seek(99);
    EXPECT_EQ(p.step(), 3u);
    p.seek(1);
    EXPECT_EQ(p.step(), 1u);
}

TEST(Playback, PlaysAtItsSpeedCarryingFractions) {
    Playback p;
    p.reset(100, true);
    p.set_speed(10.0);
    ASSERT_TRUE(p.playing());
    p.update(0.05);  // half a step
    EXPECT_EQ(p.step(), 0u);
    p.update(0.05);
    EXPECT_EQ(p.step(), 1u);
    for (int i = 0; i < 60; ++i) p.update(1.0 / 60.0);  // one more second
    EXPECT_EQ(p.step(), 11u);
}

TEST(Playback, StopsAtTheEndAndSpaceReplaysFromTheStart) {
    Playback p;
    p.reset(5, true);
    p.set_speed(100.0);
    p.update(1.0);
    EXPECT_EQ(p.step(), 5u);
    EXPECT_FALSE(p.playing());
    p.toggle();
    EXPECT_TRUE(p.playing());
    EXPECT_EQ(p.step(), 0u);
    p.toggle();
    EXPECT_FALSE(p.playing());
}

TEST(Playback, StepKeysPauseAndRestartPlays) {
    Playback p;
    p.reset(5, true);
    p.step_forward();
    EXPECT_FALSE(p.playing());
    p.last();
    p.restart();
    EXPECT_EQ(p.step(), 0u);
    EXPECT_TRUE(p.playing());
}

TEST(Playback, EmptyTimelineNeverPlays) {
    Playback p;
    p.reset(0, true);
    EXPECT_FALSE(p.playing());
    p.toggle();
    EXPECT_FALSE(p.playing());
    p.restart();
    EXPECT_FALSE(p.playing());
}

TEST(Playback, SpeedIsClampedAndIgnoresNonsense) {
    Playback p;
    p.set_speed(1e9);
    EXPECT_EQ(p.speed(), Playback::kMaxSpeed);
    p.set_speed(0.0);
    EXPECT_EQ(p.speed(), Playback::kMinSpeed);
    p.set_speed(std::nan(""));
    EXPECT_EQ(p.speed(), Playback::kMinSpeed);
}

}  // namespace
}  // namespace cocotte::studio
