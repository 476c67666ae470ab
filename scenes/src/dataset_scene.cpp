// An imported CSV + structure pair (the authors' format) as a scene: the studio opens the
// arm data of the paper's Section V, or any other file, like a generated scene.
#include <cocotte/io.hpp>
#include <cocotte/scenes/scene.hpp>
#include <cocotte/scenes/settings_fields.hpp>
#include <cocotte/scenes/uniform_source.hpp>

#include <algorithm>

namespace cocotte::scenes {
namespace {

struct ImportSettings {
    int points = 0;  // 0: all rows
    std::uint64_t seed = 1;
    double noise = 0.0;
};

// The widest output's span: more noise than that would drown any structure.
double largest_span(const Dataset& data) {
    double span = 0.0;
    for (Eigen::Index c = 0; c < data.outputs.cols(); ++c) {
        span = std::max(span, data.outputs.col(c).maxCoeff() - data.outputs.col(c).minCoeff());
    }
    return std::max(span, 1.0);
}

class DatasetScene final : public Scene {
  public:
    explicit DatasetScene(Dataset data) : data_(std::move(data)) {
        using S = ImportSettings;
        fields_ = {
            {"points", &S::points, 0, static_cast<double>(data_.size()),
             "use the first N rows (0: all " + std::to_string(data_.size()) + ")"},
            {"seed", &S::seed, 0, kMaxSeed, "random seed of the added noise"},
            {"noise", &S::noise, 0, largest_span(data_),
             "amplitude of uniform noise added to every output (and to its precision)"},
        };
    }

    std::vector<Parameter> parameters() const override {
        return describe_fields(settings_, fields_);
    }

    void set_parameter(const std::string& name, double value) override {
        assign_field(settings_, fields_, name, value);
    }

    Dataset generate() const override {
        const auto count = static_cast<std::size_t>(settings_.points);
        Dataset data = count == 0 ? data_ : data_.head(count);
        if (settings_.noise > 0.0) {
            UniformSource source(settings_.seed);
            for (Eigen::Index i = 0; i < data.outputs.rows(); ++i) {
                for (Eigen::Index c = 0; c < data.outputs.cols(); ++c) {
                    data.outputs(i, c) += source.symmetric(settings_.noise);
                    data.precisions(i, c) += settings_.noise;
                }
            }
        }
        return data;
    }

  private:
    Dataset data_;
    ImportSettings settings_;
    std::vector<Field<ImportSettings>> fields_;
};

}  // namespace

std::unique_ptr<Scene> open_dataset_scene(const std::string& csv, const std::string& structure) {
    return std::make_unique<DatasetScene>(read_dataset(csv, structure));
}

}  // namespace cocotte::scenes
