// The studio learns through the same run as the command line: with the same scene, options and
// seeds, the model it saves (--save-model) is the one `cocotte learn` finds on the files
// `cocotte generate` writes.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

std::string quote(const std::string& text) {
    std::string quoted = "'";
    for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

nlohmann::json load_json(const fs::path& path) {
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return nlohmann::json::parse(text.str());
}

// The model without the fields that name its source (the scene and its parameters).
nlohmann::json without_source(nlohmann::json model) {
    model.at("learned_with").erase("scene");
    return model;
}

// Beside the studio in the same build tree: <build>/app/studio/cocotte-studio and
// <build>/headless/cocotte.
fs::path cocotte_cli() {
    return fs::path(COCOTTE_STUDIO).parent_path().parent_path().parent_path() / "headless" /
           "cocotte";
}

class StudioOneRun : public ::testing::Test {
  protected:
    void SetUp() override {
        if (std::system("command -v xvfb-run >/dev/null 2>&1") != 0) {
            GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)";
        }
        dir_ = fs::temp_directory_path() / ("cocotte-studio-one-run-" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "config");
    }
    void TearDown() override {
        if (!dir_.empty()) fs::remove_all(dir_);
    }
    int shell(const std::string& command) const {
        const int status = std::system((command + " >" + quote((dir_ / "out.txt").string()) +
                                        " 2>" + quote((dir_ / "err.txt").string()))
                                           .c_str());
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    std::string errors() const {
        std::ifstream in(dir_ / "err.txt");
        std::ostringstream text;
        text << in.rdbuf();
        return text.str();
    }
    fs::path dir_;
};

TEST_F(StudioOneRun, SavesTheModelCocotteLearnFinds) {
    const std::string cli = quote(cocotte_cli().string());
    const std::string scene = (dir_ / "scene").string();
    ASSERT_EQ(shell(cli + " generate --scene pusher-table --points 120 --scene-seed 1 -o " +
                    quote(scene)),
              0)
        << errors();
    const fs::path learned = dir_ / "a.model.json";
    ASSERT_EQ(shell(cli + " learn --data " + quote(scene + "/data.csv") + " --structure " +
                    quote(scene + "/structure.txt") + " --metric euclidean --forest-seed 7 -o " +
                    quote(learned.string())),
              0)
        << errors();

    // A private config folder: the remembered options of a person's studio must not leak in.
    const fs::path saved = dir_ / "c.model.json";
    ASSERT_EQ(shell("cd " + quote(dir_.string()) +
                    " && XDG_CONFIG_HOME=" + quote((dir_ / "config").string()) +
                    " xvfb-run -a -s '-screen 0 1400x900x24' " + quote(COCOTTE_STUDIO) +
                    " --scene pusher-table --points 120 --scene-seed 1 --metric euclidean"
                    " --forest-seed 7 --quit-after-frames 1 --save-model " +
                    quote(saved.string())),
              0)
        << errors();
    const nlohmann::json from_files = load_json(learned);
    const nlohmann::json from_studio = load_json(saved);
    EXPECT_EQ(from_files.at("groups"), from_studio.at("groups"));
    EXPECT_EQ(without_source(from_files), without_source(from_studio));
    EXPECT_EQ(from_studio.at("learned_with").at("scene").at("name"), "pusher-table");
}

// The default predicts with the neighbour rule and --paper without it, in the studio as in
// `cocotte learn`: the same skills either way.
TEST_F(StudioOneRun, PaperTakesTheNeighbourRuleAway) {
    const auto studio_model = [&](const std::string& options, const std::string& name) {
        const fs::path saved = dir_ / name;
        EXPECT_EQ(shell("cd " + quote(dir_.string()) +
                        " && XDG_CONFIG_HOME=" + quote((dir_ / "config").string()) +
                        " xvfb-run -a -s '-screen 0 1400x900x24' " + quote(COCOTTE_STUDIO) +
                        " --scene step --points 40 " + options +
                        " --quit-after-frames 1 --save-model " + quote(saved.string())),
                  0)
            << errors();
        return load_json(saved);
    };
    const nlohmann::json by_default = studio_model("", "default.json");
    const nlohmann::json paper = studio_model("--paper", "paper.json");
    EXPECT_EQ(by_default.at("groups").at(0).at("neighbour_rule").at("neighbours"), 5);
    EXPECT_EQ(by_default.at("learned_with").at("options").at("neighbour_margin"), 0.5);
    EXPECT_FALSE(paper.at("groups").at(0).contains("neighbour_rule"));
    EXPECT_FALSE(paper.at("learned_with").at("options").contains("neighbours"));
    EXPECT_EQ(paper.at("groups").at(0).at("skills"), by_default.at("groups").at(0).at("skills"));
}

// The schema's checks run before the window opens: a bad value is named, as `cocotte` names it.
TEST(StudioOptions, ABadLearnerOptionIsNamedBeforeTheWindowOpens) {
    const fs::path err = fs::temp_directory_path() /
                         ("cocotte-studio-options-" + std::to_string(::getpid()) + ".txt");
    const int status = std::system(
        (quote(COCOTTE_STUDIO) + " --trees 0 >/dev/null 2>" + quote(err.string())).c_str());
    std::ifstream in(err);
    std::ostringstream text;
    text << in.rdbuf();
    fs::remove(err);
    EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 1) << text.str();
    EXPECT_NE(text.str().find("--trees must be a whole number from 1 to 100000, got '0'"),
              std::string::npos)
        << text.str();
}

}  // namespace
