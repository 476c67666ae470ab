// A scene: a source of experiments (a simulation, a formula or an imported file) that the
// studio can configure, generate a dataset from, and replay; plus the registry of scenes.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <cocotte/dataset.hpp>

namespace cocotte::scenes {

// One setting of a scene, with the range set_parameter accepts.
struct Parameter {
    std::string name;
    double value;
    double min;
    double max;
    std::string help;
    bool integer = false;
};

// One body at one instant, as a polygon in world coordinates (metres).
struct BodyPose {
    enum class Kind { static_body, kinematic, dynamic } kind;
    std::string label;
    std::vector<std::array<double, 2>> polygon;
};

struct ReplayFrame {
    double time;
    std::vector<BodyPose> bodies;
};

// A place on the ground worth pointing at, in world x (metres): an input of the experiment
// (where the cube started, where the table ends) or its result (where the cube came to rest).
// Named as the dataset names the value, so the scene view and the data view say the same word.
struct ReplayMark {
    std::string name;
    double x;
};

// One input of a scene's experiments and the range generate() draws it from: the box an
// explorer (`cocotte explore`) may choose experiments in.
struct InputRange {
    std::string name;
    double min;
    double max;
};

struct Replay {
    std::vector<ReplayFrame> frames;
    double result;                  // the experiment's outcome, without added noise
    std::vector<ReplayMark> marks;  // inputs first, in the dataset's order, then the result
    // Where the driven bodies are headed (the planar arm's end pose), drawn faintly under every
    // frame; empty when the action is not a pose.
    std::vector<BodyPose> target_pose;
};

class Scene {
  public:
    virtual ~Scene() = default;
    // Current values; always includes points, seed and noise.
    virtual std::vector<Parameter> parameters() const = 0;
    // Throws std::invalid_argument naming the parameter and its allowed range.
    virtual void set_parameter(const std::string& name, double value) = 0;
    // Throws std::invalid_argument on inconsistent parameters (e.g. an empty range).
    virtual Dataset generate() const = 0;
    virtual bool can_replay() const { return false; }
    // The experiment with these inputs (in the dataset's input order), frames at a fixed step.
    // Throws std::logic_error when the scene cannot replay.
    virtual Replay replay(const std::vector<double>& inputs) const;
    // The inputs generate() varies, in the dataset's order, and their current ranges; empty when
    // the scene cannot run experiments at chosen inputs. Throws as generate() on inconsistent
    // parameters.
    virtual std::vector<InputRange> input_ranges() const { return {}; }
    // One experiment per row of `inputs` (the dataset's input order, each within input_ranges()),
    // with the scene's noise drawn from `noise_seed`: a dataset shaped as generate()'s. Throws
    // std::logic_error when input_ranges() is empty, std::invalid_argument for a row outside the
    // ranges.
    virtual Dataset run_experiments(const Eigen::MatrixXd& inputs, std::uint64_t noise_seed) const;
};

struct SceneEntry {
    std::string category;
    std::string name;
    std::string description;
    std::function<std::unique_ptr<Scene>()> create;
};

// Throws std::invalid_argument unless `inputs` has one column per range and every value lies
// within its range, naming the experiment (1-based row), the input and the range.
void require_within(const std::vector<InputRange>& ranges, const Eigen::MatrixXd& inputs);

// Adds a scene; false (and no change) when the name is already taken.
bool register_scene(SceneEntry entry);
// Sorted by category, then name.
const std::vector<SceneEntry>& scene_registry();
// nullptr when no scene has that name.
const SceneEntry* find_scene(const std::string& name);

// The CSV and structure files at these paths (the authors' format) as a scene without replay:
// `points` takes the first N rows (0 = all); `noise` adds uniform noise of that amplitude to
// every output (seeded by `seed`) and to its precision. Throws cocotte::InputError on bad files.
std::unique_ptr<Scene> open_dataset_scene(const std::string& csv, const std::string& structure);

}  // namespace cocotte::scenes
