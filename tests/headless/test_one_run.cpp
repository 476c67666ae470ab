// One learned run behind every entry point: `cocotte learn` on the files `generate` writes and
// `cocotte render` on the scene itself learn the same model for the same options and seeds.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.hpp"

namespace cocotte::testing {
namespace {

// The scene and seeds of the comparison, small enough to learn in a few seconds.
const std::string kScene = "--scene pusher-table --points 120 --scene-seed 1";
const std::string kOptions = "--metric euclidean --forest-seed 7";

nlohmann::json load_json(const std::string& path) {
    return nlohmann::json::parse(read_text(path));
}

// The model without the fields that name its source (the scene and its parameters).
nlohmann::json without_source(nlohmann::json model) {
    model.at("learned_with").erase("scene");
    return model;
}

class OneRun : public ::testing::Test {
  protected:
    OneRun() : scratch_("one-run") {}
    // The model `cocotte learn` gives on the generated files with `options`.
    std::string learn(const std::string& name, const std::string& options) {
        const std::string model = scratch_ / name;
        const CliResult learned = run_cli(
            "learn --data " + quote(scratch_ / "scene/data.csv") + " --structure " +
                quote(scratch_ / "scene/structure.txt") + " " + options + " -o " + quote(model),
            scratch_);
        EXPECT_EQ(learned.exit_code, 0) << learned.err;
        return model;
    }
    void SetUp() override {
        const CliResult generated =
            run_cli("generate " + kScene + " -o " + quote(scratch_ / "scene"), scratch_);
        ASSERT_EQ(generated.exit_code, 0) << generated.err;
    }
    ScratchDir scratch_;
};

TEST_F(OneRun, LearnAndRenderLearnTheSameModel) {
    const std::string a = learn("a.model.json", kOptions);
    const std::string b = scratch_ / "b.model.json";
    const CliResult rendered =
        run_cli("render " + kScene + " " + kOptions + " --every 1000000 --size 320x180 --out " +
                    quote(scratch_ / "frames") + " --save-model " + quote(b),
                scratch_);
    ASSERT_EQ(rendered.exit_code, 0) << rendered.err;
    const nlohmann::json from_files = load_json(a);
    const nlohmann::json from_scene = load_json(b);
    ASSERT_EQ(from_files.at("groups").size(), from_scene.at("groups").size());
    for (std::size_t g = 0; g < from_files.at("groups").size(); ++g) {
        const auto& left = from_files.at("groups").at(g);
        const auto& right = from_scene.at("groups").at(g);
        EXPECT_EQ(left.at("skills"), right.at("skills")) << "group " << g;
        EXPECT_EQ(left.at("trees"), right.at("trees")) << "group " << g;
    }
    EXPECT_EQ(without_source(from_files), without_source(from_scene));

    // Each records its options, and the scene only where the points came from one.
    const auto& options = from_scene.at("learned_with").at("options");
    EXPECT_EQ(options.at("metric"), "euclidean");
    EXPECT_EQ(options.at("forest_seed"), 7);
    EXPECT_FALSE(from_files.at("learned_with").contains("scene"));
    const auto& scene = from_scene.at("learned_with").at("scene");
    EXPECT_EQ(scene.at("name"), "pusher-table");
    EXPECT_EQ(scene.at("parameters").at("points"), 120);
    EXPECT_EQ(scene.at("parameters").at("seed"), 1);
}

TEST_F(OneRun, AnotherForestSeedGivesAnotherForest) {
    const nlohmann::json seven = load_json(learn("seven.model.json", kOptions));
    const nlohmann::json eight =
        load_json(learn("eight.model.json", "--metric euclidean --forest-seed 8"));
    // The same sets and forms: the seed is the forest's only.
    EXPECT_EQ(seven.at("groups").at(0).at("skills"), eight.at("groups").at(0).at("skills"));
    EXPECT_NE(seven.at("groups").at(0).at("trees"), eight.at("groups").at(0).at("trees"));
}

// --seed is the shorthand of every seed a command has; for `learn` that is the forest's, and a
// specific seed given beside it wins.
TEST_F(OneRun, SeedIsTheShorthandAndTheSpecificSeedWins) {
    const nlohmann::json specific = load_json(learn("specific.model.json", kOptions));
    const nlohmann::json shorthand =
        load_json(learn("shorthand.model.json", "--metric euclidean --seed 7"));
    const nlohmann::json both =
        load_json(learn("both.model.json", "--metric euclidean --seed 3 --forest-seed 7"));
    EXPECT_EQ(specific, shorthand);
    EXPECT_EQ(specific, both);
}

}  // namespace
}  // namespace cocotte::testing
