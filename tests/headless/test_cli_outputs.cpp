// What the command line writes: deterministic model files in the documented format,
// prediction CSVs, evaluation tables and JSON that agree, and learning statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <cocotte/model_file.hpp>

#include "cli_runner.hpp"

namespace cocotte::testing {
namespace {

const std::string kStepData = test_support::step_data_file();
const std::string kStepStructure = test_support::step_structure_file();

using Table = std::vector<std::vector<std::string>>;

std::string trim(const std::string& text) {
    const auto begin = text.find_first_not_of(" \t\r");
    if (begin == std::string::npos) return "";
    return text.substr(begin, text.find_last_not_of(" \t\r") - begin + 1);
}

// A CSV as its rows of trimmed fields, the header first; blank lines dropped.
Table read_csv(const std::string& text) {
    Table table;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        if (trim(line).empty()) continue;
        std::vector<std::string> fields;
        std::istringstream row(line);
        for (std::string field; std::getline(row, field, ',');) fields.push_back(trim(field));
        table.push_back(fields);
    }
    return table;
}

double number(const std::string& text) {
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    EXPECT_TRUE(end != text.c_str() && *end == '\0') << "not a number: '" << text << "'";
    return value;
}

std::size_t column_of(const Table& table, const std::string& name) {
    for (std::size_t c = 0; c < table.at(0).size(); ++c) {
        if (table[0][c] == name) return c;
    }
    ADD_FAILURE() << "no column " << name;
    return 0;
}

CliResult learn(const ScratchDir& scratch, const std::string& data, const std::string& structure,
                const std::string& model, const std::string& options = "") {
    return run_cli("learn --data " + quote(data) + " --structure " + quote(structure) + " -o " +
                       quote(model) + (options.empty() ? "" : " " + options),
                   scratch);
}

CliResult predict(const ScratchDir& scratch, const std::string& model, const std::string& data,
                  const std::string& output) {
    return run_cli(
        "predict --model " + quote(model) + " --data " + quote(data) + " -o " + quote(output),
        scratch);
}

CliResult evaluate(const ScratchDir& scratch, const std::string& model, const std::string& data,
                   const std::string& structure, bool json) {
    return run_cli(std::string("evaluate ") + (json ? "--json " : "") + "--model " + quote(model) +
                       " --data " + quote(data) + " --structure " + quote(structure),
                   scratch);
}

// The step example with an extra output z = 1 - x (precision 0.05 in the structure file).
std::string step_with_z() {
    const Table table = read_csv(read_text(kStepData));
    std::string text = "x, y, y_prec, z\n";
    for (std::size_t r = 1; r < table.size(); ++r) {
        const double x = number(table[r][0]);
        text += table[r][0] + ", " + table[r][1] + ", " + table[r][2] + ", " +
                std::to_string(1.0 - x) + "\n";
    }
    return text;
}

// Every training point in exactly one skill's points, in every group.
void expect_points_partitioned(const nlohmann::json& model) {
    const auto n = model.at("training_points").get<std::size_t>();
    ASSERT_GT(model.at("groups").size(), 0u);
    for (const auto& group : model.at("groups")) {
        std::vector<int> seen(n, 0);
        for (const auto& skill : group.at("skills")) {
            for (const auto& point : skill.at("points")) {
                const auto p = point.get<std::size_t>();
                ASSERT_LT(p, n);
                ++seen[p];
            }
        }
        for (std::size_t p = 0; p < n; ++p) {
            EXPECT_EQ(seen[p], 1) << "point " << p << " in group " << group.at("outputs");
        }
    }
}

// ---- learn ----

TEST(CliOutputs, LearnIsDeterministicOnTheStepExample) {
    ScratchDir scratch("out-deterministic-step");
    const auto first = learn(scratch, kStepData, kStepStructure, scratch / "first.json");
    const auto second = learn(scratch, kStepData, kStepStructure, scratch / "second.json");
    ASSERT_EQ(first.exit_code, 0) << first.err;
    ASSERT_EQ(second.exit_code, 0) << second.err;
    const std::string model = read_text(scratch / "first.json");
    EXPECT_FALSE(model.empty());
    EXPECT_EQ(model, read_text(scratch / "second.json"));
}

TEST(CliOutputs, LearnIsDeterministicOnTheArmData) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    ScratchDir scratch("out-deterministic-arm");
    const std::string data = arm_file("training.csv");
    const std::string structure = arm_file("structure.txt");
    const auto first = learn(scratch, data, structure, scratch / "first.json");
    const auto second = learn(scratch, data, structure, scratch / "second.json");
    ASSERT_EQ(first.exit_code, 0) << first.err;
    ASSERT_EQ(second.exit_code, 0) << second.err;
    const std::string model = read_text(scratch / "first.json");
    EXPECT_EQ(model, read_text(scratch / "second.json"));

    const auto document = nlohmann::json::parse(model);
    EXPECT_EQ(document.at("format"), "cocotte-model");
    EXPECT_EQ(document.at("version"), kModelVersion);
    EXPECT_EQ(document.at("training_points"), 300);
    expect_points_partitioned(document);
}

TEST(CliOutputs, TraceFilesAreByteIdenticalAcrossRuns) {
    ScratchDir scratch("out-deterministic-trace");
    const bool arm = arm_data_present();
    const std::string data = arm ? arm_file("training.csv") : kStepData;
    const std::string structure = arm ? arm_file("structure.txt") : kStepStructure;
    for (const char* name : {"first", "second"}) {
        const auto run = learn(scratch, data, structure, scratch / (std::string(name) + ".json"),
                               "--trace " + quote(scratch / (std::string(name) + ".trace.json")));
        ASSERT_EQ(run.exit_code, 0) << run.err;
        EXPECT_NE(run.out.find("trace of "), std::string::npos) << run.out;
    }
    const std::string trace = read_text(scratch / "first.trace.json");
    EXPECT_NE(trace.find("\"format\": \"cocotte-trace\""), std::string::npos);
    EXPECT_EQ(trace, read_text(scratch / "second.trace.json"));
}

TEST(CliOutputs, ModelFileFormatAndPointsOfTheSkills) {
    ScratchDir scratch("out-model-format");
    const std::string model = scratch / "model.json";
    const auto learned = learn(scratch, kStepData, kStepStructure, model);
    ASSERT_EQ(learned.exit_code, 0) << learned.err;
    const auto document = nlohmann::json::parse(read_text(model));
    ASSERT_TRUE(document.is_object());
    EXPECT_EQ(document.at("format"), "cocotte-model");
    EXPECT_EQ(document.at("version"), kModelVersion);
    EXPECT_EQ(document.at("inputs"), nlohmann::json({"x"}));
    EXPECT_EQ(document.at("outputs"), nlohmann::json({"y"}));
    EXPECT_EQ(document.at("training_points"), 40);
    expect_points_partitioned(document);

    // Two groups: each partitions all the points on its own.
    const std::string data = scratch / "yz.csv";
    write_text(data, step_with_z());
    const std::string structure = scratch / "yz.txt";
    write_text(structure, "x\ny y_prec\nz 0.05\n\ny\nz\n");
    const std::string two_groups = scratch / "two-groups.json";
    const auto learned_two = learn(scratch, data, structure, two_groups);
    ASSERT_EQ(learned_two.exit_code, 0) << learned_two.err;
    const auto document_two = nlohmann::json::parse(read_text(two_groups));
    ASSERT_EQ(document_two.at("groups").size(), 2u);
    expect_points_partitioned(document_two);
}

// ---- predict ----

TEST(CliOutputs, PredictOnTheTrainingDataFindsTheSkillsAndTheOutputs) {
    ScratchDir scratch("out-predict-training");
    const std::string model = scratch / "model.json";
    const auto learned = learn(scratch, kStepData, kStepStructure, model);
    ASSERT_EQ(learned.exit_code, 0) << learned.err;
    const std::string predicted = scratch / "predicted.csv";
    const auto prediction = predict(scratch, model, kStepData, predicted);
    ASSERT_EQ(prediction.exit_code, 0) << prediction.err;

    std::map<std::size_t, long long> skill_of;  // training row -> skill id
    const auto document = nlohmann::json::parse(read_text(model));
    for (const auto& skill : document.at("groups").at(0).at("skills")) {
        for (const auto& point : skill.at("points")) {
            skill_of[point.get<std::size_t>()] = skill.at("id").get<long long>();
        }
    }
    const Table training = read_csv(read_text(kStepData));
    const Table output = read_csv(read_text(predicted));
    ASSERT_EQ(output.size(), training.size());
    const std::size_t rows = training.size() - 1;
    const std::size_t y = column_of(training, "y");
    const std::size_t y_prec = column_of(training, "y_prec");
    const std::size_t predicted_y = column_of(output, "y");
    const std::size_t predicted_skill = column_of(output, "model_y");
    std::size_t same_skill = 0;
    std::size_t within_precision = 0;
    for (std::size_t r = 1; r <= rows; ++r) {
        ASSERT_EQ(output[r].size(), output[0].size()) << "row " << r;
        if (static_cast<long long>(number(output[r][predicted_skill])) == skill_of.at(r - 1)) {
            ++same_skill;
        }
        const double error = std::abs(number(output[r][predicted_y]) - number(training[r][y]));
        if (error <= number(training[r][y_prec])) ++within_precision;
    }
    EXPECT_GE(10 * same_skill, 9 * rows) << same_skill << " of " << rows << " rows";
    EXPECT_GE(10 * within_precision, 9 * rows) << within_precision << " of " << rows << " rows";
}

TEST(CliOutputs, PredictWritesOneRowPerInputRowAndTheDocumentedHeader) {
    ScratchDir scratch("out-predict-shape");
    // The step example, and a fragment of it (the first 7 rows, inputs only).
    const std::string model = scratch / "model.json";
    ASSERT_EQ(learn(scratch, kStepData, kStepStructure, model).exit_code, 0);
    const Table training = read_csv(read_text(kStepData));
    std::string inputs_only = "x\n";
    for (std::size_t r = 1; r <= 7; ++r) inputs_only += training[r][0] + "\n";
    const std::string new_inputs = scratch / "new.csv";
    write_text(new_inputs, inputs_only);
    for (const auto& [data, rows] :
         std::vector<std::pair<std::string, std::size_t>>{{kStepData, 40}, {new_inputs, 7}}) {
        const std::string predicted = scratch / "predicted.csv";
        const auto prediction = predict(scratch, model, data, predicted);
        ASSERT_EQ(prediction.exit_code, 0) << prediction.err;
        const std::string text = read_text(predicted);
        EXPECT_EQ(text.substr(0, text.find('\n')), "x, y, model_y");
        const Table output = read_csv(text);
        ASSERT_EQ(output.size(), rows + 1) << data;
        for (std::size_t r = 1; r <= rows; ++r) {
            ASSERT_EQ(output[r].size(), 3u) << "row " << r;
            EXPECT_EQ(number(output[r][0]), number(training[r][0])) << "row " << r;
        }
    }

    // Several outputs: inputs, outputs, then one skill column per group.
    const std::string data = scratch / "yz.csv";
    write_text(data, step_with_z());
    for (const auto& [groups, header] : std::vector<std::pair<std::string, std::string>>{
             {"y z\n", "x, y, z, model_y_z"}, {"y\nz\n", "x, y, z, model_y, model_z"}}) {
        const std::string structure = scratch / "yz.txt";
        write_text(structure, "x\ny y_prec\nz 0.05\n\n" + groups);
        const std::string yz_model = scratch / "yz.json";
        const auto learned = learn(scratch, data, structure, yz_model);
        ASSERT_EQ(learned.exit_code, 0) << learned.err;
        const std::string predicted = scratch / "yz-predicted.csv";
        const auto prediction = predict(scratch, yz_model, data, predicted);
        ASSERT_EQ(prediction.exit_code, 0) << prediction.err;
        const std::string text = read_text(predicted);
        EXPECT_EQ(text.substr(0, text.find('\n')), header);
        EXPECT_EQ(read_csv(text).size(), 41u);
    }

    if (arm_data_present()) {
        const std::string arm_model = scratch / "arm.json";
        ASSERT_EQ(learn(scratch, arm_file("training.csv"), arm_file("structure.txt"), arm_model)
                      .exit_code,
                  0);
        const std::string predicted = scratch / "arm-predicted.csv";
        const auto prediction = predict(scratch, arm_model, arm_file("training.csv"), predicted);
        ASSERT_EQ(prediction.exit_code, 0) << prediction.err;
        const std::string text = read_text(predicted);
        EXPECT_EQ(text.substr(0, text.find('\n')),
                  "q0_0, q0_1, q0_2, q0_3, q0_4, q0_5, q0_6, q1_0, q1_1, q1_2, q1_3, q1_4, q1_5, "
                  "q1_6, x, y, z, model_x_y_z");
        EXPECT_EQ(read_csv(text).size(), 301u);
    }
}

// ---- evaluate ----

struct DimensionLine {
    std::string name;
    long long total_complexity = 0;
    long long errors = 0;
    long long points = 0;
    double percent = 0.0;
};

struct GroupLines {
    std::vector<std::string> outputs;
    long long models = 0;
    std::vector<DimensionLine> dimensions;
};

// The text form: "group <outputs>: <n> models", a header line, one line per output.
std::vector<GroupLines> parse_table(const std::string& text) {
    std::vector<GroupLines> groups;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("group", 0) == 0) {
            GroupLines group;
            const auto colon = line.find(':');
            std::istringstream names(line.substr(5, colon - 5));
            for (std::string name; names >> name;) group.outputs.push_back(name);
            std::istringstream count(line.substr(colon + 1));
            std::string word;
            count >> group.models >> word;
            EXPECT_EQ(word, "models") << line;
            groups.push_back(group);
            continue;
        }
        if (groups.empty() || line.find("total complexity") != std::string::npos) continue;
        std::istringstream fields(line);
        DimensionLine dimension;
        std::string percent;
        if (!(fields >> dimension.name >> dimension.total_complexity >> dimension.errors >>
              dimension.points >> percent)) {
            ADD_FAILURE() << "unexpected line: " << line;
            continue;
        }
        EXPECT_EQ(percent.back(), '%') << line;
        dimension.percent = number(percent.substr(0, percent.size() - 1));
        groups.back().dimensions.push_back(dimension);
    }
    return groups;
}

TEST(CliOutputs, EvaluateTextShowsEveryGroupAndDimension) {
    ScratchDir scratch("out-evaluate-text");
    const std::string model = scratch / "model.json";
    ASSERT_EQ(learn(scratch, kStepData, kStepStructure, model).exit_code, 0);
    const auto evaluated = evaluate(scratch, model, kStepData, kStepStructure, false);
    ASSERT_EQ(evaluated.exit_code, 0) << evaluated.err;
    EXPECT_NE(evaluated.out.find("total complexity"), std::string::npos) << evaluated.out;
    EXPECT_NE(evaluated.out.find("errors"), std::string::npos) << evaluated.out;
    EXPECT_NE(evaluated.out.find("points"), std::string::npos) << evaluated.out;
    const auto groups = parse_table(evaluated.out);
    ASSERT_EQ(groups.size(), 1u) << evaluated.out;
    EXPECT_EQ(groups[0].outputs, std::vector<std::string>({"y"}));
    EXPECT_EQ(groups[0].models, 2);
    ASSERT_EQ(groups[0].dimensions.size(), 1u) << evaluated.out;
    EXPECT_EQ(groups[0].dimensions[0].name, "y");
    EXPECT_EQ(groups[0].dimensions[0].total_complexity, 2);
    EXPECT_EQ(groups[0].dimensions[0].errors, 0);
    EXPECT_EQ(groups[0].dimensions[0].points, 40);
    EXPECT_EQ(groups[0].dimensions[0].percent, 0.0);

    // Two groups, and a test file where 5 of the 40 values of y are far off.
    const std::string data = scratch / "yz.csv";
    write_text(data, step_with_z());
    const std::string structure = scratch / "yz.txt";
    write_text(structure, "x\ny y_prec\nz 0.05\n\ny\nz\n");
    const std::string yz_model = scratch / "yz.json";
    ASSERT_EQ(learn(scratch, data, structure, yz_model).exit_code, 0);
    Table test = read_csv(step_with_z());
    std::string shifted = "x, y, y_prec, z\n";
    for (std::size_t r = 1; r < test.size(); ++r) {
        if (r <= 5) test[r][1] = std::to_string(number(test[r][1]) + 1.0);
        shifted += test[r][0] + ", " + test[r][1] + ", " + test[r][2] + ", " + test[r][3] + "\n";
    }
    const std::string test_data = scratch / "test.csv";
    write_text(test_data, shifted);
    const auto scored = evaluate(scratch, yz_model, test_data, structure, false);
    ASSERT_EQ(scored.exit_code, 0) << scored.err;
    const auto yz_groups = parse_table(scored.out);
    ASSERT_EQ(yz_groups.size(), 2u) << scored.out;
    EXPECT_EQ(yz_groups[0].outputs, std::vector<std::string>({"y"}));
    EXPECT_EQ(yz_groups[1].outputs, std::vector<std::string>({"z"}));
    ASSERT_EQ(yz_groups[0].dimensions.size(), 1u);
    ASSERT_EQ(yz_groups[1].dimensions.size(), 1u);
    EXPECT_EQ(yz_groups[0].dimensions[0].errors, 5) << scored.out;
    EXPECT_EQ(yz_groups[0].dimensions[0].percent, 12.5) << scored.out;
    EXPECT_EQ(yz_groups[1].dimensions[0].name, "z");
    EXPECT_EQ(yz_groups[1].dimensions[0].errors, 0) << scored.out;
    EXPECT_EQ(yz_groups[1].dimensions[0].points, 40);
}

// The JSON form parses and says what the text form says, on every available data set.
TEST(CliOutputs, EvaluateJsonAgreesWithTheText) {
    ScratchDir scratch("out-evaluate-json");
    struct Setup {
        std::string data;
        std::string structure;
    };
    std::vector<Setup> setups{{kStepData, kStepStructure}};
    // The step example with an extra output, one group of two outputs.
    const std::string yz_data = scratch / "yz.csv";
    write_text(yz_data, step_with_z());
    const std::string yz_structure = scratch / "yz.txt";
    write_text(yz_structure, "x\ny y_prec\nz 0.05\n\ny z\n");
    setups.push_back({yz_data, yz_structure});
    if (arm_data_present()) setups.push_back({arm_file("training.csv"), arm_file("structure.txt")});

    for (const auto& setup : setups) {
        SCOPED_TRACE(setup.data);
        const std::string model = scratch / "model.json";
        const auto learned = learn(scratch, setup.data, setup.structure, model);
        ASSERT_EQ(learned.exit_code, 0) << learned.err;
        const auto text = evaluate(scratch, model, setup.data, setup.structure, false);
        const auto json = evaluate(scratch, model, setup.data, setup.structure, true);
        ASSERT_EQ(text.exit_code, 0) << text.err;
        ASSERT_EQ(json.exit_code, 0) << json.err;
        nlohmann::json document;
        ASSERT_NO_THROW(document = nlohmann::json::parse(json.out)) << json.out;
        const auto groups = parse_table(text.out);
        ASSERT_EQ(document.at("groups").size(), groups.size()) << text.out << json.out;
        for (std::size_t g = 0; g < groups.size(); ++g) {
            const auto& group = document.at("groups").at(g);
            EXPECT_EQ(group.at("outputs").get<std::vector<std::string>>(), groups[g].outputs);
            EXPECT_EQ(group.at("models").get<long long>(), groups[g].models);
            ASSERT_EQ(group.at("dimensions").size(), groups[g].dimensions.size());
            for (std::size_t d = 0; d < groups[g].dimensions.size(); ++d) {
                const auto& dimension = group.at("dimensions").at(d);
                const DimensionLine& line = groups[g].dimensions[d];
                EXPECT_EQ(dimension.at("name").get<std::string>(), line.name);
                EXPECT_EQ(dimension.at("total_complexity").get<long long>(), line.total_complexity);
                EXPECT_EQ(dimension.at("errors").get<long long>(), line.errors);
                EXPECT_EQ(dimension.at("points").get<long long>(), line.points);
                EXPECT_NEAR(100.0 * dimension.at("error_rate").get<double>(), line.percent, 0.005);
            }
        }
    }
}

// ---- learn --stats ----

TEST(CliOutputs, LearnStatsPrintsTheCounters) {
    ScratchDir scratch("out-stats");
    const auto plain = learn(scratch, kStepData, kStepStructure, scratch / "plain.json");
    ASSERT_EQ(plain.exit_code, 0) << plain.err;
    EXPECT_EQ(plain.out.find("lp_solves="), std::string::npos) << plain.out;

    const auto result =
        learn(scratch, kStepData, kStepStructure, scratch / "model.json", "--stats");
    ASSERT_EQ(result.exit_code, 0) << result.err;
    const auto stats = result.out.find("stats:");
    ASSERT_NE(stats, std::string::npos) << result.out;
    std::map<std::string, double> values;
    std::istringstream words(result.out.substr(stats, result.out.find('\n', stats) - stats));
    for (std::string word; words >> word;) {
        const auto equals = word.find('=');
        if (equals == std::string::npos || equals == 0) continue;
        values[word.substr(0, equals)] = number(word.substr(equals + 1));
    }
    for (const std::string key : {"wall_seconds", "lp_solves", "merges_tried", "merges_accepted"}) {
        EXPECT_TRUE(values.contains(key)) << key << "= missing from: " << result.out;
    }
    EXPECT_GE(values["wall_seconds"], 0.0);
    EXPECT_GT(values["lp_solves"], 0.0);
    EXPECT_GT(values["merges_tried"], 0.0);
    EXPECT_LE(values["merges_accepted"], values["merges_tried"]);
}

// ---- learn --profile-lp ----

std::map<std::string, double> stats_values(const std::string& out) {
    std::map<std::string, double> values;
    const auto stats = out.find("stats:");
    if (stats == std::string::npos) return values;
    std::istringstream words(out.substr(stats, out.find('\n', stats) - stats));
    for (std::string word; words >> word;) {
        const auto equals = word.find('=');
        if (equals == std::string::npos || equals == 0) continue;
        values[word.substr(0, equals)] = number(word.substr(equals + 1));
    }
    return values;
}

// The profile of a learn, checked row by row against what the learner counted.
void check_lp_profile(const std::string& data, const std::string& structure,
                      const std::string& name) {
    ScratchDir scratch(name);
    const std::string options = "--stats --profile-lp " + quote(scratch / "lp.csv");
    const auto result = learn(scratch, data, structure, scratch / "model.json", options);
    ASSERT_EQ(result.exit_code, 0) << result.err;
    const auto stats = stats_values(result.out);
    ASSERT_TRUE(stats.contains("lp_solves")) << result.out;
    const Table table = read_csv(read_text(scratch / "lp.csv"));
    ASSERT_FALSE(table.empty());
    const std::vector<std::string> header{"sequence",     "fit",     "round",      "phase",
                                          "purpose",      "points",  "degree",     "inputs",
                                          "monomials",    "lp_rows", "lp_columns", "iterations",
                                          "microseconds", "attempt", "outcome"};
    ASSERT_EQ(table[0], header);
    ASSERT_EQ(table.size() - 1, static_cast<std::size_t>(stats.at("lp_solves")));
    ASSERT_GT(table.size(), 1u);

    const std::set<std::string> purposes{"complexity search", "family choice", "stored fit"};
    const std::set<std::string> outcomes{"added rows", "refused on the subset", "explains",
                                         "cannot explain", "failed"};
    std::set<std::string> purposes_seen;
    std::size_t failed = 0;
    double last_fit = 0.0;
    for (std::size_t r = 1; r < table.size(); ++r) {
        const auto& row = table[r];
        ASSERT_EQ(row.size(), header.size()) << "row " << r;
        EXPECT_EQ(number(row[0]), static_cast<double>(r));
        const double fit = number(row[1]);
        const double round = number(row[2]);
        if (fit != last_fit) {
            // A new fit starts at round 1, and the fit before it ended on its last solve.
            EXPECT_EQ(fit, last_fit + 1.0) << "every fit solves at least one LP, row " << r;
            EXPECT_EQ(round, 1.0) << "row " << r;
            if (r > 1) {
                EXPECT_NE(table[r - 1][14], "added rows") << "row " << r - 1;
            }
            last_fit = fit;
        } else {
            EXPECT_EQ(round, number(table[r - 1][2]) + 1.0) << "row " << r;
            EXPECT_EQ(table[r - 1][14], "added rows") << "row " << r - 1;
            EXPECT_GT(number(row[9]), number(table[r - 1][9])) << "the LP grows, row " << r;
        }
        EXPECT_TRUE(row[3] == "merging" || row[3] == "artifacts") << row[3];
        EXPECT_TRUE(purposes.contains(row[4])) << row[4];
        purposes_seen.insert(row[4]);
        const double points = number(row[5]);
        const double monomials = number(row[8]);
        const double lp_rows = number(row[9]);
        const double lp_columns = number(row[10]);
        EXPECT_GE(points, 2.0) << "a single point needs no LP, row " << r;
        EXPECT_GE(number(row[6]), 0.0);
        EXPECT_EQ(row[6] == "0", row[7].empty()) << "a constant has no inputs, row " << r;
        EXPECT_GE(monomials, 1.0);
        EXPECT_GE(lp_rows, 2.0);
        if (row[4] != "complexity search") {
            // A decide fit adds a missed point's violated side alone; the others both sides.
            EXPECT_EQ(std::fmod(lp_rows, 2.0), 0.0) << "two rows per point, row " << r;
        }
        EXPECT_LE(lp_rows, 2.0 * points);
        EXPECT_GE(lp_columns, 2.0);
        EXPECT_LE(lp_columns, monomials + 1.0);
        EXPECT_GE(number(row[11]), 0.0);
        EXPECT_GE(number(row[12]), 0.0);
        EXPECT_TRUE(outcomes.contains(row[14])) << row[14];
        EXPECT_EQ(row[13].empty(), row[14] == "failed") << "row " << r;
        if (row[14] == "failed") ++failed;
    }
    EXPECT_NE(table.back()[14], "added rows");
    EXPECT_EQ(static_cast<double>(failed), stats.at("failed_fits"));
    EXPECT_TRUE(purposes_seen.contains("complexity search"));

    // Everything but the time column is the same run to run.
    const auto again = learn(scratch, data, structure, scratch / "again.json",
                             "--profile-lp " + quote(scratch / "again.csv"));
    ASSERT_EQ(again.exit_code, 0) << again.err;
    Table second = read_csv(read_text(scratch / "again.csv"));
    Table first = table;
    ASSERT_EQ(second.size(), first.size());
    for (std::size_t r = 1; r < first.size(); ++r) first[r][12] = second[r][12] = "";
    EXPECT_EQ(first, second);
}

TEST(CliOutputs, LearnProfileLpHasOneRowPerLpSolve) {
    check_lp_profile(kStepData, kStepStructure, "out-profile-step");
}

TEST(CliOutputs, LearnProfileLpOnTheArmCountsEveryPurpose) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    check_lp_profile(arm_file("training.csv"), arm_file("structure.txt"), "out-profile-arm");
}

TEST(CliOutputs, LearnProfileLpToAMissingFolderFailsNamingIt) {
    ScratchDir scratch("out-profile-bad");
    const std::string path = scratch / "no-such-folder/lp.csv";
    const auto result = learn(scratch, kStepData, kStepStructure, scratch / "model.json",
                              "--profile-lp " + quote(path));
    EXPECT_NE(result.exit_code, 0);
    EXPECT_NE(result.err.find(path), std::string::npos) << result.err;
}

}  // namespace
}  // namespace cocotte::testing
