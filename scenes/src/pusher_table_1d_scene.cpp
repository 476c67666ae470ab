// `pusher-table-1d`: the thought experiment with its context fixed, only the pusher's stop
// varying: the paper's Fig. 3, whose three pieces A, B and C are the cube left alone, pushed
// along, and pushed off the edge.
#include <cocotte/scenes/one_output_dataset.hpp>
#include <cocotte/scenes/pusher_experiment.hpp>
#include <cocotte/scenes/scene.hpp>
#include <cocotte/scenes/settings_fields.hpp>
#include <cocotte/scenes/uniform_source.hpp>

#include <stdexcept>

namespace cocotte::scenes {
namespace {

// Metres: the middle of pusher-table's context. A third of the stops fall short of the cube
// (below x_initial - 0.5 = 1), a third push it along, a third push it off (above about
// x_edge - 0.8 = 5).
struct PusherTable1dSettings {
    int points = 300;
    std::uint64_t seed = 1;
    double noise = 0.01;
    double x_initial = 1.5;
    double x_edge = 5.8;
    double x_actuator_min = -3.0;
    double x_actuator_max = 9.0;
};

constexpr double kLowestPosition = -10.0;
constexpr double kHighestPosition = 20.0;

const std::vector<Field<PusherTable1dSettings>>& fields() {
    using S = PusherTable1dSettings;
    static const std::vector<Field<S>> all = [] {
        auto list = common_fields<S>(0.5, "amplitude of the uniform noise added to x_object (m)");
        const auto position = [&](const char* name, double S::*member, const char* help) {
            list.push_back({name, member, kLowestPosition, kHighestPosition, help});
        };
        position("x_initial", &S::x_initial, "starting centre of the cube (m)");
        position("x_edge", &S::x_edge, "position of the table's edge (m)");
        position("x_actuator_min", &S::x_actuator_min, "lowest stop of the pusher's front (m)");
        position("x_actuator_max", &S::x_actuator_max, "highest stop of the pusher's front (m)");
        return list;
    }();
    return all;
}

class PusherTable1dScene final : public Scene {
  public:
    std::vector<Parameter> parameters() const override {
        return describe_fields(settings_, fields());
    }

    void set_parameter(const std::string& name, double value) override {
        assign_field(settings_, fields(), name, value);
    }

    Dataset generate() const override {
        require_range("x_actuator", settings_.x_actuator_min, settings_.x_actuator_max);
        pusher::require_cube_on_table(settings_.x_initial, settings_.x_edge);
        Dataset data = one_output_dataset({"x_actuator"}, "x_object",
                                          static_cast<std::size_t>(settings_.points));
        UniformSource source(settings_.seed);
        for (Eigen::Index i = 0; i < data.inputs.rows(); ++i) {
            const double x_actuator =
                source.between(settings_.x_actuator_min, settings_.x_actuator_max);
            data.inputs(i, 0) = x_actuator;
            data.outputs(i, 0) =
                pusher::run(setup(x_actuator, start())).x_final + source.symmetric(settings_.noise);
            data.precisions(i, 0) = settings_.noise + pusher::kSimulationSpread;
        }
        return data;
    }

    bool can_replay() const override { return true; }

    Replay replay(const std::vector<double>& inputs) const override {
        if (inputs.size() != 1) {
            throw std::invalid_argument("pusher-table-1d replays take 1 input (x_actuator), got " +
                                        std::to_string(inputs.size()));
        }
        pusher::require_cube_on_table(settings_.x_initial, settings_.x_edge);
        // Inside the range this is the dataset's own start, so the replay gives its result.
        const double x_start =
            std::min(start(), pusher::start_position(settings_.x_initial, inputs[0]));
        // The fixed context is marked too: the ruler shows where the edge is whatever varies.
        return pusher::replay(setup(inputs[0], x_start));
    }

    std::vector<InputRange> input_ranges() const override {
        require_range("x_actuator", settings_.x_actuator_min, settings_.x_actuator_max);
        pusher::require_cube_on_table(settings_.x_initial, settings_.x_edge);
        return {{"x_actuator", settings_.x_actuator_min, settings_.x_actuator_max}};
    }

    Dataset run_experiments(const Eigen::MatrixXd& inputs,
                            std::uint64_t noise_seed) const override {
        require_within(input_ranges(), inputs);
        Dataset data =
            one_output_dataset({"x_actuator"}, "x_object", static_cast<std::size_t>(inputs.rows()));
        UniformSource noise(noise_seed);
        for (Eigen::Index i = 0; i < inputs.rows(); ++i) {
            data.inputs(i, 0) = inputs(i, 0);
            data.outputs(i, 0) = pusher::run(setup(inputs(i, 0), start())).x_final +
                                 noise.symmetric(settings_.noise);
            data.precisions(i, 0) = settings_.noise + pusher::kSimulationSpread;
        }
        return data;
    }

  private:
    pusher::Setup setup(double x_actuator, double x_start) const {
        return {settings_.x_initial, settings_.x_edge, x_actuator, x_start};
    }

    double start() const {
        return pusher::start_position(settings_.x_initial, settings_.x_actuator_min);
    }

    PusherTable1dSettings settings_;
};

std::unique_ptr<Scene> make_pusher_table_1d() {
    return std::make_unique<PusherTable1dScene>();
}

[[maybe_unused]] const bool registered = register_scene(
    {"Thought experiments", "pusher-table-1d",
     "the paper's Fig. 3: pusher-table with the cube at 1.5 m and the edge at 5.8 m, only the "
     "pusher's stop x_actuator varying; three pieces: untouched, pushed, fallen",
     make_pusher_table_1d});

}  // namespace
}  // namespace cocotte::scenes
