// `step`: the paper's Fig. 4 step function, y = low left of the step and high right of it,
// with uniform noise; no physics. COCOTTE should find two constant skills.
#include <cocotte/scenes/one_output_dataset.hpp>
#include <cocotte/scenes/scene.hpp>
#include <cocotte/scenes/settings_fields.hpp>
#include <cocotte/scenes/uniform_source.hpp>

#include <stdexcept>

namespace cocotte::scenes {
namespace {

// As assets/examples/step: noise 0.04 and precision 0.05, the margin standing for a
// measurement's resolution (and keeping the precision > 0 when the noise is 0).
constexpr double kPrecisionMargin = 0.01;

struct StepSettings {
    int points = 300;
    std::uint64_t seed = 1;
    double noise = 0.04;
    double x_min = 0.0;
    double x_max = 1.0;
    double step_at = 0.5;
    double low = 0.2;
    double high = 1.0;
};

const std::vector<Field<StepSettings>>& fields() {
    using S = StepSettings;
    static const std::vector<Field<S>> all = [] {
        auto list = common_fields<S>(10.0, "amplitude of the uniform noise added to y");
        list.push_back({"x_min", &S::x_min, -1000, 1000, "lowest x"});
        list.push_back({"x_max", &S::x_max, -1000, 1000, "highest x"});
        list.push_back({"step_at", &S::step_at, -1000, 1000, "x where y steps up"});
        list.push_back({"low", &S::low, -1000, 1000, "y left of the step"});
        list.push_back({"high", &S::high, -1000, 1000, "y right of the step"});
        return list;
    }();
    return all;
}

class StepScene final : public Scene {
  public:
    std::vector<Parameter> parameters() const override {
        return describe_fields(settings_, fields());
    }

    void set_parameter(const std::string& name, double value) override {
        assign_field(settings_, fields(), name, value);
    }

    Dataset generate() const override {
        check();
        Dataset data = one_output_dataset({"x"}, "y", static_cast<std::size_t>(settings_.points));
        UniformSource source(settings_.seed);
        for (Eigen::Index i = 0; i < data.inputs.rows(); ++i) {
            const double x = source.between(settings_.x_min, settings_.x_max);
            data.inputs(i, 0) = x;
            data.outputs(i, 0) = level(x) + source.symmetric(settings_.noise);
            data.precisions(i, 0) = settings_.noise + kPrecisionMargin;
        }
        return data;
    }

    std::vector<InputRange> input_ranges() const override {
        check();
        return {{"x", settings_.x_min, settings_.x_max}};
    }

    Dataset run_experiments(const Eigen::MatrixXd& inputs,
                            std::uint64_t noise_seed) const override {
        require_within(input_ranges(), inputs);
        Dataset data = one_output_dataset({"x"}, "y", static_cast<std::size_t>(inputs.rows()));
        UniformSource noise(noise_seed);
        for (Eigen::Index i = 0; i < inputs.rows(); ++i) {
            const double x = inputs(i, 0);
            data.inputs(i, 0) = x;
            data.outputs(i, 0) = level(x) + noise.symmetric(settings_.noise);
            data.precisions(i, 0) = settings_.noise + kPrecisionMargin;
        }
        return data;
    }

  private:
    void check() const {
        require_range("x", settings_.x_min, settings_.x_max);
        if (!(settings_.step_at > settings_.x_min && settings_.step_at < settings_.x_max)) {
            throw std::invalid_argument("step_at (" + format_double(settings_.step_at) +
                                        ") must lie strictly between x_min and x_max");
        }
    }

    double level(double x) const { return x < settings_.step_at ? settings_.low : settings_.high; }

    StepSettings settings_;
};

std::unique_ptr<Scene> make_step() {
    return std::make_unique<StepScene>();
}

[[maybe_unused]] const bool registered = register_scene(
    {"Paper figures", "step",
     "the paper's Fig. 4: a step function of x with uniform noise, no physics; two constant "
     "skills",
     make_step});

}  // namespace
}  // namespace cocotte::scenes
