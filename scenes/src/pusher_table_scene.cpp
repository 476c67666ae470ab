// `pusher-table`: the paper's thought experiment (Fig. 1) with its context varying: where the
// cube starts, where the table ends, and where the pusher stops.
#include <cocotte/scenes/one_output_dataset.hpp>
#include <cocotte/scenes/pusher_experiment.hpp>
#include <cocotte/scenes/scene.hpp>
#include <cocotte/scenes/settings_fields.hpp>
#include <cocotte/scenes/uniform_source.hpp>

#include <algorithm>
#include <stdexcept>

namespace cocotte::scenes {
namespace {

// Metres. A third of the stops fall short of the cube (x_actuator < x_initial - 0.5), a third
// push it along, a third push it off (x_actuator > about x_edge - 0.8). The context varies
// over 0.2 m against the action's 12 m because the random forest that assigns skills cuts
// along the axes: its staircase along the oblique frontiers (x_actuator = x_initial - 0.5,
// x_actuator = x_edge - 0.8) mislabels a band that grows with the context's width. Measured
// with the true labels on 300 points: 3-4% of 2000 test points wrong for a 1 m context over a
// 6.5 m action, about 1% for 0.2 m over 12 m. COCOTTE's own error with these defaults, seeds
// 1-10 (test seed + 1000): 0.6-2.1%, three skills every time.
struct PusherTableSettings {
    int points = 300;
    std::uint64_t seed = 1;
    double noise = 0.01;
    double x_initial_min = 1.4;
    double x_initial_max = 1.6;
    double x_edge_min = 5.7;
    double x_edge_max = 5.9;
    double x_actuator_min = -3.0;
    double x_actuator_max = 9.0;
};

// Wide enough for any layout the studio may try, small enough to simulate in milliseconds.
constexpr double kLowestPosition = -10.0;
constexpr double kHighestPosition = 20.0;

const std::vector<Field<PusherTableSettings>>& fields() {
    using S = PusherTableSettings;
    static const std::vector<Field<S>> all = [] {
        auto list = common_fields<S>(0.5, "amplitude of the uniform noise added to x_object (m)");
        const auto position = [&](const char* name, double S::*member, const char* help) {
            list.push_back({name, member, kLowestPosition, kHighestPosition, help});
        };
        position("x_initial_min", &S::x_initial_min, "lowest starting centre of the cube (m)");
        position("x_initial_max", &S::x_initial_max, "highest starting centre of the cube (m)");
        position("x_edge_min", &S::x_edge_min, "lowest position of the table's edge (m)");
        position("x_edge_max", &S::x_edge_max, "highest position of the table's edge (m)");
        position("x_actuator_min", &S::x_actuator_min, "lowest stop of the pusher's front (m)");
        position("x_actuator_max", &S::x_actuator_max, "highest stop of the pusher's front (m)");
        return list;
    }();
    return all;
}

class PusherTableScene final : public Scene {
  public:
    std::vector<Parameter> parameters() const override {
        return describe_fields(settings_, fields());
    }

    void set_parameter(const std::string& name, double value) override {
        assign_field(settings_, fields(), name, value);
    }

    Dataset generate() const override {
        check();
        Dataset data = one_output_dataset({"x_initial", "x_edge", "x_actuator"}, "x_object",
                                          static_cast<std::size_t>(settings_.points));
        UniformSource source(settings_.seed);
        for (Eigen::Index i = 0; i < data.inputs.rows(); ++i) {
            pusher::Setup setup{};
            setup.x_initial = source.between(settings_.x_initial_min, settings_.x_initial_max);
            setup.x_edge = source.between(settings_.x_edge_min, settings_.x_edge_max);
            setup.x_actuator = source.between(settings_.x_actuator_min, settings_.x_actuator_max);
            setup.x_start = start();
            data.inputs.row(i) << setup.x_initial, setup.x_edge, setup.x_actuator;
            data.outputs(i, 0) = pusher::run(setup).x_final + source.symmetric(settings_.noise);
            data.precisions(i, 0) = settings_.noise + pusher::kSimulationSpread;
        }
        return data;
    }

    bool can_replay() const override { return true; }

    Replay replay(const std::vector<double>& inputs) const override {
        if (inputs.size() != 3) {
            throw std::invalid_argument(
                "pusher-table replays take 3 inputs (x_initial, x_edge, x_actuator), got " +
                std::to_string(inputs.size()));
        }
        pusher::require_cube_on_table(inputs[0], inputs[1]);
        // Inside the ranges this is the dataset's own start, so the replay gives its result.
        const double x_start = std::min(start(), pusher::start_position(inputs[0], inputs[2]));
        return pusher::replay({inputs[0], inputs[1], inputs[2], x_start});
    }

    std::vector<InputRange> input_ranges() const override {
        check();
        return {{"x_initial", settings_.x_initial_min, settings_.x_initial_max},
                {"x_edge", settings_.x_edge_min, settings_.x_edge_max},
                {"x_actuator", settings_.x_actuator_min, settings_.x_actuator_max}};
    }

    Dataset run_experiments(const Eigen::MatrixXd& inputs,
                            std::uint64_t noise_seed) const override {
        require_within(input_ranges(), inputs);
        Dataset data = one_output_dataset({"x_initial", "x_edge", "x_actuator"}, "x_object",
                                          static_cast<std::size_t>(inputs.rows()));
        UniformSource noise(noise_seed);
        for (Eigen::Index i = 0; i < inputs.rows(); ++i) {
            const pusher::Setup setup{inputs(i, 0), inputs(i, 1), inputs(i, 2), start()};
            data.inputs.row(i) = inputs.row(i);
            data.outputs(i, 0) = pusher::run(setup).x_final + noise.symmetric(settings_.noise);
            data.precisions(i, 0) = settings_.noise + pusher::kSimulationSpread;
        }
        return data;
    }

  private:
    void check() const {
        require_range("x_initial", settings_.x_initial_min, settings_.x_initial_max);
        require_range("x_edge", settings_.x_edge_min, settings_.x_edge_max);
        require_range("x_actuator", settings_.x_actuator_min, settings_.x_actuator_max);
        pusher::require_cube_on_table(settings_.x_initial_max, settings_.x_edge_min);
    }

    double start() const {
        return pusher::start_position(settings_.x_initial_min, settings_.x_actuator_min);
    }

    PusherTableSettings settings_;
};

std::unique_ptr<Scene> make_pusher_table() {
    return std::make_unique<PusherTableScene>();
}

[[maybe_unused]] const bool registered = register_scene(
    {"Thought experiments", "pusher-table",
     "the paper's Fig. 1: a pusher stops short of a cube, pushes it along the table, or pushes "
     "it off the edge into a bin; inputs x_initial, x_edge, x_actuator, output the cube's final "
     "x",
     make_pusher_table});

}  // namespace
}  // namespace cocotte::scenes
