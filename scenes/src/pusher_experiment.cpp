// One pusher-and-table experiment in Box2D 2.4: the world, the pusher's braking profile, and
// the poses recorded for a replay.
#include <cocotte/scenes/pusher_experiment.hpp>

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include <cocotte/io.hpp>

namespace cocotte::scenes::pusher {
namespace {

// The bin's walls are slippery so that a fallen cube always slides down into the notch.
constexpr float kBinFriction = 0.2f;
constexpr double kWallThickness = 0.3;
constexpr int kVelocityIterations = 8;
constexpr int kPositionIterations = 3;

// Stored in each body's user data, so that a replay can name what it draws.
enum class Label : std::uintptr_t { table, bin, floor, cube, pusher };

const char* label_name(b2Body* body) {
    switch (static_cast<Label>(body->GetUserData().pointer)) {
        case Label::table:
            return "table";
        case Label::bin:
            return "bin";
        case Label::floor:
            return "floor";
        case Label::cube:
            return "cube";
        case Label::pusher:
            return "pusher";
    }
    return "body";
}

b2Body* create_body(b2World& world, b2BodyType type, Label label,
                    b2Vec2 position = b2Vec2(0.0f, 0.0f)) {
    b2BodyDef definition;
    definition.type = type;
    definition.position = position;
    definition.userData.pointer = static_cast<std::uintptr_t>(label);
    return world.CreateBody(&definition);
}

b2Vec2 point(double x, double y) {
    return b2Vec2(static_cast<float>(x), static_cast<float>(y));
}

void add_polygon(b2Body* body, std::initializer_list<b2Vec2> corners, float friction,
                 float density = 0.0f) {
    b2PolygonShape shape;
    const std::vector<b2Vec2> points(corners);
    shape.Set(points.data(), static_cast<int32>(points.size()));
    b2FixtureDef fixture;
    fixture.shape = &shape;
    fixture.friction = friction;
    fixture.density = density;
    body->CreateFixture(&fixture);
}

void add_box(b2Body* body, double left, double bottom, double right, double top, float friction,
             float density = 0.0f) {
    add_polygon(body,
                {point(left, bottom), point(right, bottom), point(right, top), point(left, top)},
                friction, density);
}

// The table, the bin under its edge and the floor, as static bodies with their labels.
void build_ground(b2World& world, const Setup& setup, double table_left) {
    const double edge = setup.x_edge;
    const double notch_x = edge + kBinNotchOffset;
    const double notch_y = -kBinDepth;
    const double bin_bottom = notch_y - kWallThickness;
    // 45-degree sides: the left one meets the table's side kBinNotchOffset above the notch.
    const double left_rim_y = notch_y + kBinNotchOffset;
    const double right_rim_x = notch_x + kBinDepth - kTableThickness;
    const double right_rim_y = notch_y + (right_rim_x - notch_x);

    b2Body* table = create_body(world, b2_staticBody, Label::table);
    add_box(table, table_left, -kTableThickness, edge, 0.0, static_cast<float>(kTableFriction));

    // The bin: a wall continuing the table's side down to the V, the V's left side, its right.
    b2Body* bin = create_body(world, b2_staticBody, Label::bin);
    add_box(bin, edge - kWallThickness, left_rim_y, edge, -kTableThickness, kBinFriction);
    add_polygon(bin,
                {point(edge - kWallThickness, bin_bottom), point(notch_x, bin_bottom),
                 point(notch_x, notch_y), point(edge, left_rim_y),
                 point(edge - kWallThickness, left_rim_y)},
                kBinFriction);
    add_polygon(bin,
                {point(notch_x, bin_bottom), point(right_rim_x + kWallThickness, bin_bottom),
                 point(right_rim_x + kWallThickness, right_rim_y), point(right_rim_x, right_rim_y),
                 point(notch_x, notch_y)},
                kBinFriction);

    b2Body* floor = create_body(world, b2_staticBody, Label::floor);
    add_box(floor, table_left, bin_bottom - kWallThickness, right_rim_x + 2.0, bin_bottom,
            static_cast<float>(kTableFriction));
}

BodyPose::Kind kind_of(const b2Body* body) {
    switch (body->GetType()) {
        case b2_staticBody:
            return BodyPose::Kind::static_body;
        case b2_kinematicBody:
            return BodyPose::Kind::kinematic;
        default:
            return BodyPose::Kind::dynamic;
    }
}

ReplayFrame capture(b2World& world, double time) {
    ReplayFrame frame{time, {}};
    for (b2Body* body = world.GetBodyList(); body; body = body->GetNext()) {
        for (const b2Fixture* fixture = body->GetFixtureList(); fixture;
             fixture = fixture->GetNext()) {
            const auto* shape = static_cast<const b2PolygonShape*>(fixture->GetShape());
            BodyPose pose{kind_of(body), label_name(body), {}};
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

}  // namespace

double start_position(double lowest_x_initial, double lowest_x_actuator) {
    return std::min(lowest_x_initial - kCubeSize / 2, lowest_x_actuator) - 0.5;
}

void require_cube_on_table(double highest_x_initial, double lowest_x_edge) {
    if (highest_x_initial + kCubeSize / 2 < lowest_x_edge) return;
    throw std::invalid_argument(
        "the cube must start wholly on the table: the largest x_initial (" +
        format_double(highest_x_initial) + ") plus half the cube (" + format_double(kCubeSize / 2) +
        ") must be less than the smallest x_edge (" + format_double(lowest_x_edge) + ")");
}

Outcome run(const Setup& setup, std::vector<ReplayFrame>* frames) {
    b2World world(b2Vec2(0.0f, static_cast<float>(-kGravity)));
    // One step's travel of room for the aligned start below.
    const double table_left =
        std::min(setup.x_start - kPusherWidth, setup.x_initial - kCubeSize / 2) - 1.1;
    build_ground(world, setup, table_left);
    b2Body* cube =
        create_body(world, b2_dynamicBody, Label::cube, point(setup.x_initial, kCubeSize / 2));
    add_box(cube, -kCubeSize / 2, -kCubeSize / 2, kCubeSize / 2, kCubeSize / 2,
            static_cast<float>(kTableFriction), 1.0f);

    // The travel is a whole number of steps at full speed: a partial last step would hand the
    // cube a lower, varying speed to slide on from (the 7 mm sawtooth of a first spike).
    const double step_travel = kPusherSpeed * kTimeStep;
    const double travel = std::max(0.0, setup.x_actuator - setup.x_start);
    const int moving_steps = static_cast<int>(std::ceil(travel / step_travel - 1e-9));
    const double x_start = setup.x_actuator - moving_steps * step_travel;
    b2Body* pusher =
        create_body(world, b2_kinematicBody, Label::pusher, point(x_start, kPusherClearance));
    // Frictionless, so that it pushes the cube along without lifting it.
    add_box(pusher, -kPusherWidth, 0.0, 0.0, kPusherHeight, 0.0f);

    const int step_limit = moving_steps + static_cast<int>(std::ceil(kSettleSeconds / kTimeStep));
    if (frames) frames->push_back(capture(world, 0.0));
    int step = 0;
    for (; step < step_limit; ++step) {
        const bool moving = step < moving_steps;
        if (!moving && !cube->IsAwake()) return {cube->GetWorldCenter().x, step * kTimeStep, true};
        pusher->SetLinearVelocity(b2Vec2(moving ? static_cast<float>(kPusherSpeed) : 0.0f, 0.0f));
        world.Step(static_cast<float>(kTimeStep), kVelocityIterations, kPositionIterations);
        if (frames) frames->push_back(capture(world, (step + 1) * kTimeStep));
    }
    return {cube->GetWorldCenter().x, step * kTimeStep, false};
}

Replay replay(const Setup& setup) {
    Replay replay;
    replay.result = run(setup, &replay.frames).x_final;
    replay.marks = {{"x_initial", setup.x_initial},
                    {"x_edge", setup.x_edge},
                    {"x_actuator", setup.x_actuator},
                    {"x_object", replay.result}};
    return replay;
}

}  // namespace cocotte::scenes::pusher
