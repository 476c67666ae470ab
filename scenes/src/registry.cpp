// The scene registry: scenes add themselves from their own files at static initialisation,
// as in Box2D's testbed, so adding a scene touches no other file.
#include <cocotte/scenes/scene.hpp>

#include <cocotte/io.hpp>

#include <algorithm>
#include <stdexcept>
#include <tuple>

namespace cocotte::scenes {
namespace {

// A function-local static: registrations run from other files' static initialisers, whose
// order relative to this file is unspecified.
std::vector<SceneEntry>& registry() {
    static std::vector<SceneEntry> entries;
    return entries;
}

bool comes_before(const SceneEntry& a, const SceneEntry& b) {
    return std::tie(a.category, a.name) < std::tie(b.category, b.name);
}

}  // namespace

Replay Scene::replay(const std::vector<double>& /*inputs*/) const {
    throw std::logic_error("this scene cannot replay its experiments");
}

Dataset Scene::run_experiments(const Eigen::MatrixXd& /*inputs*/,
                               std::uint64_t /*noise_seed*/) const {
    throw std::logic_error("this scene cannot run experiments at chosen inputs");
}

void require_within(const std::vector<InputRange>& ranges, const Eigen::MatrixXd& inputs) {
    if (static_cast<std::size_t>(inputs.cols()) != ranges.size()) {
        throw std::invalid_argument("an experiment takes " + std::to_string(ranges.size()) +
                                    " inputs, got " + std::to_string(inputs.cols()));
    }
    for (Eigen::Index row = 0; row < inputs.rows(); ++row) {
        for (std::size_t j = 0; j < ranges.size(); ++j) {
            const double value = inputs(row, static_cast<Eigen::Index>(j));
            if (!(value >= ranges[j].min && value <= ranges[j].max)) {
                throw std::invalid_argument(
                    "experiment " + std::to_string(row + 1) + ": " + ranges[j].name + " = " +
                    format_double(value) + " is outside its range [" +
                    format_double(ranges[j].min) + ", " + format_double(ranges[j].max) + "]");
            }
        }
    }
}

bool register_scene(SceneEntry entry) {
    std::vector<SceneEntry>& entries = registry();
    if (find_scene(entry.name) != nullptr) return false;
    const auto place = std::upper_bound(entries.begin(), entries.end(), entry, comes_before);
    entries.insert(place, std::move(entry));
    return true;
}

const std::vector<SceneEntry>& scene_registry() {
    return registry();
}

const SceneEntry* find_scene(const std::string& name) {
    const std::vector<SceneEntry>& entries = registry();
    const auto found = std::find_if(entries.begin(), entries.end(),
                                    [&](const SceneEntry& entry) { return entry.name == name; });
    return found == entries.end() ? nullptr : &*found;
}

}  // namespace cocotte::scenes
