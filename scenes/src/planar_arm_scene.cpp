// `planar-arm`: a 2D analogue of the paper's robot arm experiment in Box2D. An arm of two
// revolute links hangs from a mount high above a table; its motors drive both joints from their
// start angles to their end angles at constant rates, and the arm leaves a cube alone, pushes it
// left along the table or pushes it off the edge into a V-shaped bin.
#include <cocotte/scenes/scene.hpp>
#include <cocotte/scenes/settings_fields.hpp>
#include <cocotte/scenes/uniform_source.hpp>

#include <box2d/box2d.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <cocotte/io.hpp>

namespace cocotte::scenes {
namespace {

// ---- Geometry (metres, radians) -------------------------------------------------------------

// Metre-sized bodies keep Box2D's 1 cm polygon skin small next to them.
constexpr double kCubeSize = 0.5;
constexpr double kTableThickness = 0.3;
// The edge is on the left: the arm swings down from the right and pushes leftward, and the
// bin is where its longest pushes end.
constexpr double kTableEdge = -1.2;
constexpr double kTableRight = 1.8;
// The shoulder hangs high above the table; the straight arm reaches down to 0.1 m above the
// table top, so the links sweep through the cube's layer but never touch the table. The long
// arm keeps the swing's angles small: the tip's x is then nearly linear in the joint angles and
// it moves nearly level through the cube's layer, so a push ends where a plane in the end
// angles says (a short arm's sines and steep tip made the pushed regime a degree-6 surface that
// swallowed the untouched cubes).
constexpr double kShoulderX = 0.0;
constexpr double kShoulderY = 4.2;
constexpr double kUpperArmLength = 2.0;
constexpr double kForearmLength = 2.1;
constexpr double kLinkWidth = 0.14;
// The bin under the edge, as pusher-table's (mirrored): a 90-degree V whose notch lies
// kBinNotchOffset beyond the edge, so that a fallen cube seats in the notch whichever face it lands
// on and its final position is the notch's, not a roll's.
constexpr double kBinNotchOffset = 0.8;
constexpr double kBinDepth = 1.6;
constexpr double kWallThickness = 0.3;

// ---- Physics ----------------------------------------------------------------------------------

constexpr double kGravity = 9.8;
// Low friction, as pusher-table's: a cube struck at any height slides rather than tips.
constexpr float kTableFriction = 0.5f;
constexpr float kBinFriction = 0.2f;
constexpr float kLinkFriction = 0.0f;
constexpr float kCubeDensity = 4.0f;
// Links far heavier than the cube (a forearm of 8.8 kg against a cube of 1 kg), as a real arm
// is: a light link struck by the cube was knocked back and whipped it on when its motor caught
// up, sending the cube metres past the arm's end pose.
constexpr float kLinkDensity = 30.0f;
// Each joint turns at its own constant rate toward its end angle (the paper's arm moved each
// joint from start to end at a constant rate), ramping up to it and down from it at a bounded
// acceleration. The ramp down is what makes a push end where the arm ends: the tip then slows
// at most kShoulderAcceleration * 4.1 m = 2.05 m/s^2, less than friction stops a free cube
// (kTableFriction * g = 4.9 m/s^2), so a pushed cube stays against the arm and comes to rest
// with it instead of sliding on by a distance that depends on which joint stopped last.
constexpr double kShoulderRate = 0.2;          // rad/s
constexpr double kElbowRate = 0.15;            // rad/s
constexpr double kShoulderAcceleration = 0.5;  // rad/s^2
constexpr double kElbowAcceleration = 0.5;     // rad/s^2
// Enough torque that the cube never stalls a joint; the motor's speed is what is bounded.
constexpr float kMotorTorque = 1000.0f;
// The motor's speed is the profile's plus this gain times the angle it lags by.
constexpr double kHoldGain = 20.0;
// The experiment runs on until the arm is this close to its end pose (or the time limit), so
// the replay ends on it.
constexpr double kArrived = 0.002;
constexpr double kTimeStep = 1.0 / 60.0;
constexpr int kVelocityIterations = 8;
constexpr int kPositionIterations = 3;
// Time to settle after both joints have arrived, before the experiment is cut short.
constexpr double kSettleSeconds = 10.0;
// The simulation's own spread, measured from noiseless reruns: 1000 default experiments (seed
// 1), each rerun with its four angles moved by 1e-4 rad (shifting the four angle ranges by
// 1e-4 moves every draw by that), the change of the result per regime. Untouched (379): within
// 0.6 mm. Pushed along (412): median 0.7 mm, 99th percentile 4.5 mm in x and 3.3 mm in y,
// largest 3.2 cm in x and 2.4 cm in y (cubes left tilted against the arm's tip). In the bin
// (209): 99th percentile 4 mm in x, 5.1 mm in y. 2 cm, four times the roughest regime's 99th
// percentile: the roughest regime sets the precision.
constexpr double kSimulationSpread = 0.02;

// Collision groups: the arm's links touch the cube only (the arm is mounted beside the table,
// so it passes over the table's plane), the cube touches everything.
constexpr std::uint16_t kGroundCategory = 0x1;
constexpr std::uint16_t kCubeCategory = 0x2;
constexpr std::uint16_t kArmCategory = 0x4;

// ---- Settings -----------------------------------------------------------------------------------

// Angles are in radians: the shoulder's from straight down, counter-clockwise positive (the arm
// swings right as it grows); the elbow's is the forearm's angle to the upper arm, same sense.
// The arm starts nearly straight and swung to the right, its tip already in the cube's layer
// but right of every cube, and swings left through the layer: it meets the cube's side, never
// its top, and the push is smooth in the end angles. The end angles reach from short of the
// cube (untouched) past it (pushed left) to past the edge (pushed off). The arm cannot push
// right: it would have to start left of the cube, and one box of start angles and cube
// positions that holds starts on both sides also holds starts inside the cube.
struct PlanarArmSettings {
    int points = 300;
    std::uint64_t seed = 1;
    double noise = 0.01;
    double x_initial_min = -0.75;
    double x_initial_max = 0.45;
    double shoulder_start_min = 0.25;
    double shoulder_start_max = 0.3;
    double elbow_start_min = -0.05;
    double elbow_start_max = 0.05;
    double shoulder_end_min = -0.35;
    double shoulder_end_max = 0.3;
    double elbow_end_min = -0.1;
    double elbow_end_max = 0.1;
};

constexpr double kLowestPosition = kTableEdge + kCubeSize / 2;
constexpr double kHighestPosition = kTableRight - kCubeSize;
constexpr double kAngleLimit = 3.2;

const std::vector<Field<PlanarArmSettings>>& fields() {
    using S = PlanarArmSettings;
    static const std::vector<Field<S>> all = [] {
        auto list = common_fields<S>(0.5,
                                     "amplitude of the uniform noise added to x_object "
                                     "and y_object (m)");
        list.push_back({"x_initial_min", &S::x_initial_min, kLowestPosition, kHighestPosition,
                        "lowest starting centre of the cube (m)"});
        list.push_back({"x_initial_max", &S::x_initial_max, kLowestPosition, kHighestPosition,
                        "highest starting centre of the cube (m)"});
        const auto angle = [&](const char* name, double S::*member, const char* help) {
            list.push_back({name, member, -kAngleLimit, kAngleLimit, help});
        };
        angle("shoulder_start_min", &S::shoulder_start_min,
              "lowest start angle of the shoulder, from straight down (rad)");
        angle("shoulder_start_max", &S::shoulder_start_max,
              "highest start angle of the shoulder, from straight down (rad)");
        angle("elbow_start_min", &S::elbow_start_min,
              "lowest start angle of the elbow, forearm to upper arm (rad)");
        angle("elbow_start_max", &S::elbow_start_max,
              "highest start angle of the elbow, forearm to upper arm (rad)");
        angle("shoulder_end_min", &S::shoulder_end_min, "lowest end angle of the shoulder (rad)");
        angle("shoulder_end_max", &S::shoulder_end_max, "highest end angle of the shoulder (rad)");
        angle("elbow_end_min", &S::elbow_end_min, "lowest end angle of the elbow (rad)");
        angle("elbow_end_max", &S::elbow_end_max, "highest end angle of the elbow (rad)");
        return list;
    }();
    return all;
}

// ---- One experiment ---------------------------------------------------------------------------

struct Setup {
    double x_initial;
    std::array<double, 2> start;  // shoulder, elbow
    std::array<double, 2> end;
};

struct Outcome {
    double x_final;
    double y_final;
};

enum class Label : std::uintptr_t { table, bin, floor, mount, cube, upper_arm, forearm };

const char* label_name(Label label) {
    switch (label) {
        case Label::table:
            return "table";
        case Label::bin:
            return "bin";
        case Label::floor:
            return "floor";
        case Label::mount:
            return "mount";
        case Label::cube:
            return "cube";
        case Label::upper_arm:
            return "upper arm";
        case Label::forearm:
            return "forearm";
    }
    return "body";
}

b2Vec2 point(double x, double y) {
    return b2Vec2(static_cast<float>(x), static_cast<float>(y));
}

b2Body* create_body(b2World& world, b2BodyType type, Label label, b2Vec2 position = b2Vec2_zero,
                    double angle = 0.0) {
    b2BodyDef definition;
    definition.type = type;
    definition.position = position;
    definition.angle = static_cast<float>(angle);
    definition.userData.pointer = static_cast<std::uintptr_t>(label);
    return world.CreateBody(&definition);
}

void add_polygon(b2Body* body, const std::vector<b2Vec2>& corners, float friction,
                 std::uint16_t category, std::uint16_t touches, float density = 0.0f) {
    b2PolygonShape shape;
    shape.Set(corners.data(), static_cast<int32>(corners.size()));
    b2FixtureDef fixture;
    fixture.shape = &shape;
    fixture.friction = friction;
    fixture.density = density;
    fixture.filter.categoryBits = category;
    fixture.filter.maskBits = touches;
    body->CreateFixture(&fixture);
}

std::vector<b2Vec2> box(double left, double bottom, double right, double top) {
    return {point(left, bottom), point(right, bottom), point(right, top), point(left, top)};
}

// The ground, built edge-outward: `outward` metres beyond the table's (left) edge is world x
// kTableEdge - outward. b2PolygonShape::Set takes the convex hull, so mirrored corners need no
// reordering.
b2Vec2 beyond_edge(double outward, double y) {
    return point(kTableEdge - outward, y);
}

void build_ground(b2World& world) {
    const double notch_u = kBinNotchOffset;
    const double notch_y = -kBinDepth;
    const double bin_bottom = notch_y - kWallThickness;
    const double near_rim_y = notch_y + kBinNotchOffset;
    const double far_rim_u = notch_u + kBinDepth - kTableThickness;
    const double far_rim_y = notch_y + (far_rim_u - notch_u);
    const std::uint16_t cube_only = kCubeCategory;

    b2Body* table = create_body(world, b2_staticBody, Label::table);
    add_polygon(table, box(kTableEdge, -kTableThickness, kTableRight, 0.0), kTableFriction,
                kGroundCategory, cube_only);
    // The bin: a wall continuing the table's side down to the V, the V's near side, its far one.
    b2Body* bin = create_body(world, b2_staticBody, Label::bin);
    add_polygon(bin,
                {beyond_edge(-kWallThickness, near_rim_y), beyond_edge(0, near_rim_y),
                 beyond_edge(0, -kTableThickness), beyond_edge(-kWallThickness, -kTableThickness)},
                kBinFriction, kGroundCategory, cube_only);
    add_polygon(bin,
                {beyond_edge(-kWallThickness, bin_bottom), beyond_edge(notch_u, bin_bottom),
                 beyond_edge(notch_u, notch_y), beyond_edge(0, near_rim_y),
                 beyond_edge(-kWallThickness, near_rim_y)},
                kBinFriction, kGroundCategory, cube_only);
    add_polygon(
        bin,
        {beyond_edge(notch_u, bin_bottom), beyond_edge(far_rim_u + kWallThickness, bin_bottom),
         beyond_edge(far_rim_u + kWallThickness, far_rim_y), beyond_edge(far_rim_u, far_rim_y),
         beyond_edge(notch_u, notch_y)},
        kBinFriction, kGroundCategory, cube_only);
    // A wall beyond the bin: a cube struck hard enough to fly over the bin drops back into it.
    // Three cubes above the table: the arm pushes at under 1 m/s, so a cube leaves the edge
    // low, and a wall as tall as the mount only made the scene view's picture busier.
    const double wall_top = 3 * kCubeSize;
    add_polygon(
        bin,
        {beyond_edge(far_rim_u, far_rim_y), beyond_edge(far_rim_u + kWallThickness, far_rim_y),
         beyond_edge(far_rim_u + kWallThickness, wall_top), beyond_edge(far_rim_u, wall_top)},
        kBinFriction, kGroundCategory, cube_only);
    b2Body* floor = create_body(world, b2_staticBody, Label::floor);
    add_polygon(floor,
                {beyond_edge(far_rim_u + 1.0, bin_bottom - kWallThickness),
                 point(kTableRight, bin_bottom - kWallThickness), point(kTableRight, bin_bottom),
                 beyond_edge(far_rim_u + 1.0, bin_bottom)},
                kTableFriction, kGroundCategory, cube_only);
    // The bracket the shoulder turns in; it touches nothing.
    b2Body* mount = create_body(world, b2_staticBody, Label::mount);
    add_polygon(mount,
                box(kShoulderX - 0.3, kShoulderY + 0.05, kShoulderX + 0.3, kShoulderY + 0.25), 0.0f,
                kGroundCategory, 0);
}

// Where the links lie for these joint angles: each link's centre and its angle from straight
// down (Box2D's body angle, since a link's local axis points down).
struct LinkPlacement {
    b2Vec2 centre;
    double angle;
};

std::array<LinkPlacement, 2> place_links(const std::array<double, 2>& angles) {
    const double a1 = angles[0], a2 = angles[0] + angles[1];
    const double elbow_x = kShoulderX + kUpperArmLength * std::sin(a1);
    const double elbow_y = kShoulderY - kUpperArmLength * std::cos(a1);
    return {{{point(kShoulderX + 0.5 * kUpperArmLength * std::sin(a1),
                    kShoulderY - 0.5 * kUpperArmLength * std::cos(a1)),
              a1},
             {point(elbow_x + 0.5 * kForearmLength * std::sin(a2),
                    elbow_y - 0.5 * kForearmLength * std::cos(a2)),
              a2}}};
}

double link_length(int link) {
    return link == 0 ? kUpperArmLength : kForearmLength;
}

// A link's rectangle in its own frame: centred, its length along the local y axis.
std::vector<b2Vec2> link_shape(int link) {
    const double half = 0.5 * link_length(link);
    return box(-kLinkWidth / 2, -half, kLinkWidth / 2, half);
}

// The link's corners in the world for a placement (for the target pose and the start check).
std::vector<std::array<double, 2>> link_polygon(int link, const LinkPlacement& placement) {
    std::vector<std::array<double, 2>> corners;
    const double c = std::cos(placement.angle), s = std::sin(placement.angle);
    for (const b2Vec2& v : link_shape(link)) {
        corners.push_back(
            {placement.centre.x + c * v.x - s * v.y, placement.centre.y + s * v.x + c * v.y});
    }
    return corners;
}

// The leftmost x of the arm's part at or below the cube's top (plus a margin), for these joint
// angles: the arm's links clipped to that slab. +infinity when the whole arm is above it.
double leftmost_in_cube_layer(const std::array<double, 2>& angles) {
    constexpr double kTop = kCubeSize + 0.02;
    const auto links = place_links(angles);
    double leftmost = std::numeric_limits<double>::infinity();
    for (int link = 0; link < 2; ++link) {
        const auto corners = link_polygon(link, links[static_cast<std::size_t>(link)]);
        for (std::size_t k = 0; k < corners.size(); ++k) {
            const auto& p = corners[k];
            const auto& q = corners[(k + 1) % corners.size()];
            if (p[1] <= kTop) leftmost = std::min(leftmost, p[0]);
            if ((p[1] - kTop) * (q[1] - kTop) < 0) {
                const double along = (kTop - p[1]) / (q[1] - p[1]);
                leftmost = std::min(leftmost, p[0] + along * (q[0] - p[0]));
            }
        }
    }
    return leftmost;
}

// The arm must start clear of the cube: where it reaches down into the cube's layer, it must
// be to the right of the cube's right face (it then sweeps left into the cube's side, never
// down onto its top, where the slanted link would squeeze the cube out like a wedge).
void require_start_clear_of_cube(const std::array<double, 2>& start, double x_initial) {
    constexpr double kClearance = 0.02;
    const double leftmost = leftmost_in_cube_layer(start);
    const double right_face = x_initial + kCubeSize / 2;
    if (leftmost > right_face + kClearance) return;
    throw std::invalid_argument(
        "the arm must start clear of the cube: shoulder_start " + format_double(start[0]) +
        " and elbow_start " + format_double(start[1]) + " reach into the cube's layer at x = " +
        format_double(leftmost) + " m, left of the cube's right face at " +
        format_double(right_face) + " m + " + format_double(kClearance) + " (x_initial " +
        format_double(x_initial) + "): lower x_initial_max or raise shoulder_start_min");
}

BodyPose::Kind kind_of(const b2Body* body, Label label) {
    // The links are dynamic in Box2D, but driven: drawn as the pusher is, apart from the cube.
    if (label == Label::upper_arm || label == Label::forearm) return BodyPose::Kind::kinematic;
    return body->GetType() == b2_staticBody ? BodyPose::Kind::static_body : BodyPose::Kind::dynamic;
}

ReplayFrame capture(b2World& world, double time) {
    ReplayFrame frame{time, {}};
    for (b2Body* body = world.GetBodyList(); body; body = body->GetNext()) {
        const auto label = static_cast<Label>(body->GetUserData().pointer);
        for (const b2Fixture* fixture = body->GetFixtureList(); fixture;
             fixture = fixture->GetNext()) {
            const auto* shape = static_cast<const b2PolygonShape*>(fixture->GetShape());
            BodyPose pose{kind_of(body, label), label_name(label), {}};
            for (int32 k = 0; k < shape->m_count; ++k) {
                const b2Vec2 corner = body->GetWorldPoint(shape->m_vertices[k]);
                pose.polygon.push_back({corner.x, corner.y});
            }
            frame.bodies.push_back(std::move(pose));
        }
    }
    // Box2D lists the newest body first; drawing order is creation order.
    std::reverse(frame.bodies.begin(), frame.bodies.end());
    return frame;
}

// One joint's commanded angle over time: a trapezoidal speed profile from start to end that
// cruises at `rate` (a triangle when the travel is too short to reach it).
class JointProfile {
  public:
    JointProfile(double start, double end, double rate, double acceleration)
        : start_(start),
          travel_(std::abs(end - start)),
          sign_(end >= start ? 1.0 : -1.0),
          acceleration_(acceleration),
          peak_(std::min(rate, std::sqrt(travel_ * acceleration))),
          ramp_(peak_ / acceleration) {}

    double duration() const { return peak_ > 0 ? 2 * ramp_ + cruise() : 0.0; }

    double angle(double t) const { return start_ + sign_ * covered(t); }

    double speed(double t) const {
        if (t <= 0 || t >= duration()) return 0.0;
        const double slowing_from = ramp_ + cruise();
        const double magnitude = t < ramp_          ? acceleration_ * t
                                 : t < slowing_from ? peak_
                                                    : acceleration_ * (duration() - t);
        return sign_ * magnitude;
    }

  private:
    double cruise() const { return peak_ > 0 ? travel_ / peak_ - ramp_ : 0.0; }

    double covered(double t) const {
        if (t <= 0) return 0.0;
        if (t >= duration()) return travel_;
        const double slowing_from = ramp_ + cruise();
        if (t < ramp_) return 0.5 * acceleration_ * t * t;
        if (t < slowing_from) return 0.5 * peak_ * ramp_ + peak_ * (t - ramp_);
        const double left = duration() - t;
        return travel_ - 0.5 * acceleration_ * left * left;
    }

    double start_, travel_, sign_, acceleration_, peak_, ramp_;
};

Outcome run(const Setup& setup, std::vector<ReplayFrame>* frames = nullptr) {
    require_start_clear_of_cube(setup.start, setup.x_initial);
    b2World world(b2Vec2(0.0f, static_cast<float>(-kGravity)));
    build_ground(world);
    b2Body* cube =
        create_body(world, b2_dynamicBody, Label::cube, point(setup.x_initial, kCubeSize / 2));
    add_polygon(cube, box(-kCubeSize / 2, -kCubeSize / 2, kCubeSize / 2, kCubeSize / 2),
                kTableFriction, kCubeCategory, kGroundCategory | kArmCategory, kCubeDensity);

    const auto placed = place_links(setup.start);
    std::array<b2Body*, 2> links{};
    for (int link = 0; link < 2; ++link) {
        const auto& at = placed[static_cast<std::size_t>(link)];
        b2Body* body =
            create_body(world, b2_dynamicBody, link == 0 ? Label::upper_arm : Label::forearm,
                        at.centre, at.angle);
        add_polygon(body, link_shape(link), kLinkFriction, kArmCategory, kCubeCategory,
                    kLinkDensity);
        links[static_cast<std::size_t>(link)] = body;
    }
    b2Body* mount = world.GetBodyList();
    while (mount && static_cast<Label>(mount->GetUserData().pointer) != Label::mount)
        mount = mount->GetNext();
    // The joints' reference angles make joint angle 0 the straight-down arm and the start pose
    // read as setup.start.
    const std::array<b2Body*, 2> parents{mount, links[0]};
    const std::array<b2Vec2, 2> pivots{
        point(kShoulderX, kShoulderY),
        point(kShoulderX + kUpperArmLength * std::sin(setup.start[0]),
              kShoulderY - kUpperArmLength * std::cos(setup.start[0]))};
    std::array<b2RevoluteJoint*, 2> joints{};
    for (std::size_t j = 0; j < 2; ++j) {
        b2RevoluteJointDef definition;
        definition.Initialize(parents[j], links[j], pivots[j]);
        definition.referenceAngle -= static_cast<float>(setup.start[j]);
        definition.enableMotor = true;
        definition.maxMotorTorque = kMotorTorque;
        joints[j] = static_cast<b2RevoluteJoint*>(world.CreateJoint(&definition));
    }
    const std::array<JointProfile, 2> profiles{
        JointProfile(setup.start[0], setup.end[0], kShoulderRate, kShoulderAcceleration),
        JointProfile(setup.start[1], setup.end[1], kElbowRate, kElbowAcceleration)};
    const std::array<double, 2> rates{kShoulderRate, kElbowRate};
    const double moving_seconds = std::max(profiles[0].duration(), profiles[1].duration());
    const int moving_steps = static_cast<int>(std::ceil(moving_seconds / kTimeStep));
    const int step_limit = moving_steps + static_cast<int>(std::ceil(kSettleSeconds / kTimeStep));

    if (frames) frames->push_back(capture(world, 0.0));
    for (int step = 0; step < step_limit; ++step) {
        const bool arrived = std::abs(joints[0]->GetJointAngle() - setup.end[0]) < kArrived &&
                             std::abs(joints[1]->GetJointAngle() - setup.end[1]) < kArrived;
        if (step >= moving_steps && arrived && !cube->IsAwake()) break;
        // The motor follows the profile's angle at the end of this step: its speed, plus a
        // correction for the lag, bounded so that a blocked link cannot whip round after.
        const double t = (step + 1) * kTimeStep;
        for (std::size_t j = 0; j < 2; ++j) {
            const double lag = profiles[j].angle(t) - joints[j]->GetJointAngle();
            joints[j]->SetMotorSpeed(static_cast<float>(
                std::clamp(profiles[j].speed(t) + kHoldGain * lag, -2 * rates[j], 2 * rates[j])));
        }
        // A motor never lets its link sleep while it corrects; the cube alone decides the end.
        for (b2Body* link : links) link->SetAwake(true);
        world.Step(static_cast<float>(kTimeStep), kVelocityIterations, kPositionIterations);
        if (frames) frames->push_back(capture(world, t));
    }
    const b2Vec2 centre = cube->GetWorldCenter();
    return {centre.x, centre.y};
}

// ---- The scene ----------------------------------------------------------------------------------

const std::vector<std::string>& input_names() {
    static const std::vector<std::string> names = {"x_initial", "shoulder_start", "elbow_start",
                                                   "shoulder_end", "elbow_end"};
    return names;
}

class PlanarArmScene final : public Scene {
  public:
    std::vector<Parameter> parameters() const override {
        return describe_fields(settings_, fields());
    }

    void set_parameter(const std::string& name, double value) override {
        assign_field(settings_, fields(), name, value);
    }

    Dataset generate() const override {
        check();
        Dataset data = empty_dataset(static_cast<Eigen::Index>(settings_.points));
        UniformSource source(settings_.seed);
        const PlanarArmSettings& s = settings_;
        for (Eigen::Index i = 0; i < data.inputs.rows(); ++i) {
            Setup setup{};
            setup.x_initial = source.between(s.x_initial_min, s.x_initial_max);
            setup.start = {source.between(s.shoulder_start_min, s.shoulder_start_max),
                           source.between(s.elbow_start_min, s.elbow_start_max)};
            setup.end = {source.between(s.shoulder_end_min, s.shoulder_end_max),
                         source.between(s.elbow_end_min, s.elbow_end_max)};
            record(data, i, setup, source);
        }
        return data;
    }

    std::vector<InputRange> input_ranges() const override {
        check();
        const PlanarArmSettings& s = settings_;
        return {{"x_initial", s.x_initial_min, s.x_initial_max},
                {"shoulder_start", s.shoulder_start_min, s.shoulder_start_max},
                {"elbow_start", s.elbow_start_min, s.elbow_start_max},
                {"shoulder_end", s.shoulder_end_min, s.shoulder_end_max},
                {"elbow_end", s.elbow_end_min, s.elbow_end_max}};
    }

    Dataset run_experiments(const Eigen::MatrixXd& inputs,
                            std::uint64_t noise_seed) const override {
        require_within(input_ranges(), inputs);
        Dataset data = empty_dataset(inputs.rows());
        UniformSource noise(noise_seed);
        for (Eigen::Index i = 0; i < inputs.rows(); ++i) {
            const Setup setup{
                inputs(i, 0), {inputs(i, 1), inputs(i, 2)}, {inputs(i, 3), inputs(i, 4)}};
            record(data, i, setup, noise);
        }
        return data;
    }

    bool can_replay() const override { return true; }

    Replay replay(const std::vector<double>& inputs) const override {
        if (inputs.size() != input_names().size()) {
            throw std::invalid_argument(
                "planar-arm replays take 5 inputs (x_initial, shoulder_start, elbow_start, "
                "shoulder_end, elbow_end), got " +
                std::to_string(inputs.size()));
        }
        const Setup setup{inputs[0], {inputs[1], inputs[2]}, {inputs[3], inputs[4]}};
        Replay replay;
        const Outcome outcome = run(setup, &replay.frames);
        replay.result = outcome.x_final;
        replay.marks = {{"x_initial", setup.x_initial}, {"x_object", outcome.x_final}};
        const auto target = place_links(setup.end);
        for (int link = 0; link < 2; ++link) {
            replay.target_pose.push_back(
                {BodyPose::Kind::kinematic, link == 0 ? "upper arm" : "forearm",
                 link_polygon(link, target[static_cast<std::size_t>(link)])});
        }
        return replay;
    }

  private:
    static Dataset empty_dataset(Eigen::Index rows) {
        Dataset data;
        data.input_names = input_names();
        data.output_names = {"x_object", "y_object"};
        data.groups = {OutputGroup{{0, 1}}};
        data.inputs.resize(rows, static_cast<Eigen::Index>(data.input_names.size()));
        data.outputs.resize(rows, 2);
        data.precisions.resize(rows, 2);
        return data;
    }

    // Runs the experiment and writes it as row i, its noise drawn from `noise`.
    void record(Dataset& data, Eigen::Index i, const Setup& setup, UniformSource& noise) const {
        data.inputs.row(i) << setup.x_initial, setup.start[0], setup.start[1], setup.end[0],
            setup.end[1];
        const Outcome outcome = run(setup);
        data.outputs(i, 0) = outcome.x_final + noise.symmetric(settings_.noise);
        data.outputs(i, 1) = outcome.y_final + noise.symmetric(settings_.noise);
        data.precisions(i, 0) = settings_.noise + kSimulationSpread;
        data.precisions(i, 1) = settings_.noise + kSimulationSpread;
    }

    void check() const {
        const PlanarArmSettings& s = settings_;
        require_range("x_initial", s.x_initial_min, s.x_initial_max);
        require_range("shoulder_start", s.shoulder_start_min, s.shoulder_start_max);
        require_range("elbow_start", s.elbow_start_min, s.elbow_start_max);
        require_range("shoulder_end", s.shoulder_end_min, s.shoulder_end_max);
        require_range("elbow_end", s.elbow_end_min, s.elbow_end_max);
        // The lowest start poses are at the ranges' corners or where the forearm points
        // straight down; the corners and a fine grid between them stand for all.
        constexpr int kSamples = 16;
        for (int a = 0; a <= kSamples; ++a)
            for (int b = 0; b <= kSamples; ++b) {
                const double u = static_cast<double>(a) / kSamples;
                const double v = static_cast<double>(b) / kSamples;
                require_start_clear_of_cube(
                    {s.shoulder_start_min + u * (s.shoulder_start_max - s.shoulder_start_min),
                     s.elbow_start_min + v * (s.elbow_start_max - s.elbow_start_min)},
                    s.x_initial_max);
            }
    }

    PlanarArmSettings settings_;
};

std::unique_ptr<Scene> make_planar_arm() {
    return std::make_unique<PlanarArmScene>();
}

[[maybe_unused]] const bool registered = register_scene(
    {"Robot experiments", "planar-arm",
     "a 2D analogue of the paper's arm: two motor-driven links hanging over a table push a cube "
     "along it or off its edge into a bin, or leave it; inputs x_initial and the joints' start "
     "and end angles, outputs the cube's final x and y",
     make_planar_arm});

}  // namespace
}  // namespace cocotte::scenes
