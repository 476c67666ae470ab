// Model files written while the classifier was OpenCV's random forest (model versions 1 and 2)
// keep predicting what OpenCV predicted: predictions.txt beside them was written by that program
// (core/data/opencv-forests/README.md), and every prediction of every file must match it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include <cocotte/io.hpp>
#include <cocotte/model_file.hpp>

#include "../support/datasets.hpp"

namespace cocotte {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(COCOTTE_CORE_TEST_DATA_DIR);

// The files, by a name used in predictions.txt. The fuzz seeds v1-* and v2-* are real files of
// both versions, kept as the old program wrote them.
const std::vector<std::pair<std::string, fs::path>>& model_files() {
    static const std::vector<std::pair<std::string, fs::path>> files = [] {
        const fs::path seeds = kData.parent_path().parent_path() / "fuzz" / "corpus" / "model";
        std::vector<std::pair<std::string, fs::path>> list = {
            {"arm80-v1", kData / "arm80-v1" / "model.json"},
            {"arm300-6-trees", kData / "opencv-forests" / "arm300-6-trees.json"},
        };
        for (const char* seed :
             {"v2-arm-100-points", "v1-arm-100-points", "v2-step-1-tree", "v1-step-1-tree",
              "v2-step-3-trees", "v1-step-3-trees", "v2-three-sub-forests",
              "v2-degree-1-in-two-inputs", "v1-degree-1-in-two-inputs"}) {
            list.emplace_back(seed, seeds / (std::string(seed) + ".json"));
        }
        return list;
    }();
    return files;
}

// Every split threshold of the file's OpenCV forests, per input, as the file writes them.
std::vector<std::vector<double>> thresholds_per_input(const fs::path& file, std::size_t inputs) {
    std::ifstream in(file);
    const nlohmann::json document = nlohmann::json::parse(in);
    std::vector<std::vector<double>> thresholds(inputs);
    for (const auto& group : document.at("groups")) {
        std::vector<std::string> texts;
        if (group.contains("forest")) texts.push_back(group.at("forest").get<std::string>());
        if (group.contains("forests")) {
            for (const auto& text : group.at("forests")) texts.push_back(text.get<std::string>());
        }
        for (const std::string& text : texts) {
            if (text.empty()) continue;
            const nlohmann::json forest = nlohmann::json::parse(text);
            for (const auto& tree : forest.at("trees")) {
                for (const auto& node : tree.at("nodes")) {
                    if (!node.contains("splits")) continue;
                    const auto& split = node.at("splits").at(0);
                    const double at = split.contains("le") ? split.at("le").get<double>()
                                                           : split.at("gt").get<double>();
                    thresholds.at(split.at("var").get<std::size_t>()).push_back(at);
                }
            }
        }
    }
    return thresholds;
}

std::uint64_t splitmix64(std::uint64_t& state) {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

// Points around the forests' thresholds: a coordinate is either uniform over the thresholds'
// span widened by a tenth on each side, or exactly a threshold, or the double just above or
// below it (where comparing as float and comparing as double disagree).
Eigen::MatrixXd points_near_thresholds(const std::vector<std::vector<double>>& thresholds,
                                       int count) {
    std::uint64_t state = 20161;
    const auto unit = [&] { return static_cast<double>(splitmix64(state) >> 11) * 0x1.0p-53; };
    Eigen::MatrixXd points(count, static_cast<Eigen::Index>(thresholds.size()));
    for (int i = 0; i < count; ++i) {
        for (std::size_t c = 0; c < thresholds.size(); ++c) {
            const std::vector<double>& at = thresholds[c];
            double low = -1.0, high = 1.0;
            if (!at.empty()) {
                low = *std::min_element(at.begin(), at.end());
                high = *std::max_element(at.begin(), at.end());
                const double margin = std::max(0.1 * (high - low), 1e-3);
                low -= margin;
                high += margin;
            }
            const double draw = unit();
            double value = low + unit() * (high - low);
            if (!at.empty() && draw < 0.5) {
                value = at[static_cast<std::size_t>(unit() * static_cast<double>(at.size()))];
                if (draw < 0.2) value = std::nextafter(value, HUGE_VAL);
                if (draw > 0.4) value = std::nextafter(value, -HUGE_VAL);
            }
            points(i, static_cast<Eigen::Index>(c)) = value;
        }
    }
    return points;
}

// One line: "NAME POINTS: SKILL/MARGIN ...", per point of group 0 then of group 1 ...: the set id
// predicted, and how many more trees voted for it than for the runner-up (a vote that one tree
// casts otherwise shows there even when the majority holds).
std::string prediction_line(const std::string& name, const std::string& points, const Model& model,
                            const Eigen::MatrixXd& inputs) {
    std::ostringstream line;
    line << name << ' ' << points << ':';
    const Prediction prediction = model.predict(inputs);
    for (std::size_t g = 0; g < model.groups.size(); ++g) {
        const Classifier& classifier = model.groups[g].classifier;
        const std::vector<double> margins = classifier.vote_margins(inputs);
        for (std::size_t i = 0; i < margins.size(); ++i) {
            line << ' ' << prediction.skills[g][i] << '/'
                 << std::lround(margins[i] * classifier.trees());
        }
    }
    return line.str();
}

std::vector<std::string> lines_now(bool with_dev_rows) {
    std::vector<std::string> lines;
    for (const auto& [name, file] : model_files()) {
        const Model model = load_model(file);
        const auto thresholds = thresholds_per_input(file, model.input_names.size());
        lines.push_back(prediction_line(name, "near-thresholds", model,
                                        points_near_thresholds(thresholds, 1500)));
        if (with_dev_rows && model.input_names.size() == 14) {
            // The first 1000 rows of the arm's held-out data.
            const CsvTable table = read_csv(test_support::arm_file("dev.csv"));
            Eigen::MatrixXd inputs = select_columns(table, model.input_names).topRows(1000);
            lines.push_back(prediction_line(name, "dev-1000", model, inputs));
        }
    }
    return lines;
}

std::map<std::string, std::string> golden_lines() {
    std::ifstream in(kData / "opencv-forests" / "predictions.txt");
    std::map<std::string, std::string> lines;
    for (std::string line; std::getline(in, line);) {
        lines[line.substr(0, line.find(':'))] = line;
    }
    return lines;
}

// The predictions of a line that differ from the golden line's, by position.
std::string differences(const std::string& line, const std::string& golden) {
    std::istringstream now(line.substr(line.find(':') + 1)),
        then(golden.substr(golden.find(':') + 1));
    std::ostringstream out;
    std::size_t position = 0, count = 0;
    for (std::string a, b; static_cast<bool>(now >> a) | static_cast<bool>(then >> b);
         ++position, a.clear(), b.clear()) {
        if (a != b && ++count <= 5) out << " [" << position << "] " << b << " -> " << a;
    }
    if (count > 0) out << " (" << count << " of " << position << " differ)";
    return out.str();
}

TEST(OpenCvForests, OldModelFilesPredictAsOpenCvDid) {
    // Without the arm data beside the repository, only the points near the thresholds.
    const bool dev_rows = test_support::arm_data_present();
    const std::vector<std::string> lines = lines_now(dev_rows);
    // COCOTTE_WRITE_OPENCV_PREDICTIONS=FILE writes the golden file instead: run only with the
    // program whose classifier was OpenCV's (the README beside the file).
    if (const char* out = std::getenv("COCOTTE_WRITE_OPENCV_PREDICTIONS")) {
        ASSERT_TRUE(dev_rows) << test_support::arm_data_missing_message();
        std::ofstream file(out);
        for (const std::string& line : lines) file << line << '\n';
        GTEST_SKIP() << "wrote " << out;
    }
    const auto golden = golden_lines();
    if (dev_rows) {
        EXPECT_EQ(golden.size(), lines.size());
    }
    for (const std::string& line : lines) {
        const std::string key = line.substr(0, line.find(':'));
        ASSERT_TRUE(golden.count(key)) << key;
        EXPECT_EQ(differences(line, golden.at(key)), "") << key;
    }
}

}  // namespace
}  // namespace cocotte
