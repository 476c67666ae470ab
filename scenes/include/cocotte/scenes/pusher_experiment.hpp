// The paper's thought experiment (Fig. 1) in Box2D: a pusher moves along a table toward a cube
// that it leaves alone, pushes along, or pushes off the edge into a V-shaped bin.
#pragma once

#include <vector>

#include <cocotte/scenes/scene.hpp>

namespace cocotte::scenes::pusher {

// Geometry in metres. Metre-sized bodies keep Box2D's 1 cm polygon skin small next to them.
inline constexpr double kCubeSize = 1.0;
inline constexpr double kPusherWidth = 0.5;
inline constexpr double kPusherHeight = 0.4;
// The pusher glides above the table (kinematic bodies ignore static ones anyway); a low push
// keeps the cube from tipping forward before it reaches the edge.
inline constexpr double kPusherClearance = 0.15;
inline constexpr double kTableThickness = 0.3;
// The bin under the edge: a 90-degree V whose notch lies kBinNotchOffset right of the edge and
// kBinDepth below the table top. A fallen cube slides into the notch and seats on two faces
// whichever face it lands on, so its final x is the notch's: x_edge + 1, smooth in x_edge,
// unlike a flat floor where the face it lands on decides how far it rolls.
inline constexpr double kBinNotchOffset = 1.0;
inline constexpr double kBinDepth = 2.0;
inline constexpr double kGravity = 9.8;
inline constexpr double kTableFriction = 0.2;
// The pusher runs at kPusherSpeed and stops dead at x_actuator. The cube it pushes leaves it
// at that speed and slides on about v^2 / (2 mu g) = 0.255 m (Box2D's integration takes off
// half a step's travel): a clean jump at first contact that keeps "untouched" and "pushed"
// apart. A pusher that brakes gently keeps the cube against it, and the two regimes then meet
// in a kink; COCOTTE's small early sets straddle a kink and grow into one overfitted skill (on
// data of pusher-table's shape with a kink, 3 seeds in 8 gave a fourth skill or more than 2%
// test error at 300 points). The low friction also narrows the band where the decelerating
// cube pitches over the edge, friction * size / 2 from it.
inline constexpr double kPusherSpeed = 1.0;
inline constexpr double kSlideDistance =
    kPusherSpeed * kPusherSpeed / (2 * kTableFriction * kGravity);
inline constexpr double kTimeStep = 1.0 / 60.0;
// Time to settle after the pusher stops before the experiment is cut short.
inline constexpr double kSettleSeconds = 10.0;
// The simulation's own spread around its smooth regimes, measured on 4000 noiseless
// pusher-table experiments: none when untouched; 0 to +4.9 mm when pushed (the contact's skin
// overlap, between 0 and Box2D's 5 mm linear slop, depends on where in a step the pusher first
// meets the cube), i.e. at most 2.5 mm from the regime's middle line; +-3.5 mm in the bin, as
// the cube seats. Rounded up to 5 mm. A few experiments (3 in 4000), in the centimetre where
// the cube only just falls off the edge, lie up to 1 cm off.
inline constexpr double kSimulationSpread = 0.005;

// x_actuator is where the pusher's front face stops; x_initial and the result are the cube's
// centre; x_start is the pusher front's starting point, left of the cube (the run starts it up
// to one step's travel further left, so that it moves for a whole number of steps).
struct Setup {
    double x_initial;
    double x_edge;
    double x_actuator;
    double x_start;
};

struct Outcome {
    double x_final;  // the cube's centre when it came to rest (or at the time limit)
    double seconds;  // simulated time
    bool rested;     // false when the time limit cut the experiment short
};

// Where every experiment of a scene starts its pusher: left of every cube and every target,
// so that the pusher always moves right and reaches full speed before the cube.
double start_position(double lowest_x_initial, double lowest_x_actuator);

// Throws std::invalid_argument unless the cube starts wholly on the table.
void require_cube_on_table(double highest_x_initial, double lowest_x_edge);

// Runs one experiment; when `frames` is given, appends the poses after every step.
Outcome run(const Setup& setup, std::vector<ReplayFrame>* frames = nullptr);

// The experiment run and recorded for a replay, with its marks: x_initial, x_edge and
// x_actuator as the setup gives them, and x_object, the cube's final centre (the result).
Replay replay(const Setup& setup);

}  // namespace cocotte::scenes::pusher
