// libFuzzer target: cocotte::model_from_json on arbitrary bytes.
// Bad input must end in InputError only; a model that loads must write back to a file that
// loads to the same model, hold a partition of training points, and predict without failing.
#include <cmath>
#include <cstdint>
#include <set>
#include <string>

#include <cocotte/io.hpp>
#include <cocotte/model_file.hpp>

#include "fuzz_check.hpp"

namespace {

void check_model(const cocotte::Model& model) {
    FUZZ_CHECK(!model.input_names.empty());
    FUZZ_CHECK(!model.groups.empty());
    // Every skill has points, and a point is in one skill of its group (the learner's
    // partition), each index a training point.
    for (const cocotte::GroupModel& group : model.groups) {
        std::set<cocotte::PointIndex> seen;
        for (const cocotte::Skill& skill : group.skills) {
            FUZZ_CHECK(!skill.points.empty());
            for (const cocotte::PointIndex point : skill.points) {
                FUZZ_CHECK(point < model.training_points);
                FUZZ_CHECK(seen.insert(point).second);
            }
        }
    }
    const std::string written = cocotte::model_to_json(model);
    const cocotte::Model again = cocotte::model_from_json(written, "fuzz.rewritten.json");
    FUZZ_CHECK(cocotte::model_to_json(again) == written);

    const auto inputs = static_cast<Eigen::Index>(model.input_names.size());
    Eigen::MatrixXd points(3, inputs);
    points.row(0).setZero();
    points.row(1).setOnes();
    points.row(2).setConstant(-1e6);
    const cocotte::Prediction prediction = model.predict(points);
    FUZZ_CHECK(prediction.outputs.rows() == 3);
    FUZZ_CHECK(prediction.outputs.cols() == static_cast<Eigen::Index>(model.output_names.size()));
    FUZZ_CHECK(prediction.skills.size() == model.groups.size());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text = cocotte::fuzz::as_text(data, size);
    cocotte::Model model;
    try {
        model = cocotte::model_from_json(text, "fuzz.json");
    } catch (const cocotte::InputError& error) {
        FUZZ_CHECK(error.file() == "fuzz.json");
        return 0;
    }
    check_model(model);
    return 0;
}
