// Tests of the model file: exact round trips and a clear InputError for every kind of damage.
#include <cocotte/model_file.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <cocotte/io.hpp>
#include <cocotte/learner.hpp>

#include "../support/datasets.hpp"
#include "../support/scratch.hpp"

namespace cocotte {
namespace {

using nlohmann::json;

const std::string kFile = "models/step.json";

// y = 0 for x < 10 and 5 from x = 10, x = 0..19, precision 0.1.
Dataset step_dataset() {
    Dataset data;
    data.input_names = {"x"};
    data.output_names = {"y"};
    data.groups = {OutputGroup{{0}}};
    data.inputs.resize(20, 1);
    data.outputs.resize(20, 1);
    data.precisions = Eigen::MatrixXd::Constant(20, 1, 0.1);
    for (int i = 0; i < 20; ++i) {
        data.inputs(i, 0) = i;
        data.outputs(i, 0) = i < 10 ? 0.0 : 5.0;
    }
    return data;
}

const Model& step_model() {
    static const Model model = [] {
        LearnOptions options;
        options.trees = 10;
        return learn(step_dataset(), options);
    }();
    return model;
}

Form make_form(Family family, std::vector<double> center, std::vector<double> half_range,
               std::vector<double> coefficients) {
    Form form;
    form.exponents = exponent_tuples(family.degree, family.inputs.size());
    form.family = std::move(family);
    form.center = std::move(center);
    form.half_range = std::move(half_range);
    form.coefficients = std::move(coefficients);
    return form;
}

// Two inputs (a, b), two outputs in one group (u, v) and one more group (w); skills with
// non-constant forms whose coefficients need every digit.
Model hand_model() {
    Model model;
    model.input_names = {"a", "b"};
    model.output_names = {"u", "v", "w"};
    model.training_points = 8;
    model.options = "hand-made";
    Eigen::MatrixXd inputs(8, 2);
    inputs << 0, 0, 0.1, 0.3, 0.2, 0.1, 0.3, 0.2, 0.7, 0.8, 0.8, 0.6, 0.9, 0.9, 1.0, 0.7;

    GroupModel first;
    first.outputs = {0, 1};
    Skill left{4, {0, 1, 2, 3}, {}};
    left.models.push_back(DimensionModel{
        make_form(Family{1, {0}}, {0.15}, {0.15}, {0.1 + 1e-13, 1.0 / 3.0}), 2, 0.25, {0, 3}});
    left.models.push_back(DimensionModel{Form::constant(-2.0 / 7.0), 1, 0.0, {1}});
    Skill right{9, {4, 5, 6, 7}, {}};
    right.models.push_back(
        DimensionModel{make_form(Family{2, {0, 1}}, {0.85, 0.75}, {0.15, 0.15},
                                 {1.0, -0.5, 0.25, std::acos(-1.0), 1e-300, -123456.789}),
                       5,
                       0.9999999999,
                       {4, 5, 7}});
    right.models.push_back(DimensionModel{
        make_form(Family{3, {1}}, {0.75}, {0.15}, {0.0, 1.0, -1.0, 0.5}), 4, 0.5, {6}});
    first.skills = {left, right};
    first.classifier =
        Classifier::train(inputs, {4, 4, 4, 4, 9, 9, 9, 9}, ForestOptions{5, 0, 2, 3}, 1);
    model.groups.push_back(first);

    GroupModel second;
    second.outputs = {2};
    second.skills = {Skill{
        0, {0, 1, 2, 3, 4, 5, 6, 7}, {DimensionModel{Form::constant(42.5), 1, 0.125, {2, 5}}}}};
    second.classifier = Classifier::train(inputs, std::vector<SetId>(8, 0), ForestOptions{}, 1);
    model.groups.push_back(second);
    return model;
}

Eigen::MatrixXd query_points(const Model& model, int count) {
    std::mt19937 random(1);
    std::uniform_real_distribution<double> uniform(-2.0, 22.0);
    Eigen::MatrixXd points(count, static_cast<Eigen::Index>(model.input_names.size()));
    for (Eigen::Index i = 0; i < points.rows(); ++i) {
        for (Eigen::Index j = 0; j < points.cols(); ++j) points(i, j) = uniform(random);
    }
    return points;
}

void expect_same_predictions(const Model& x, const Model& y, const Eigen::MatrixXd& points) {
    const Prediction px = x.predict(points);
    const Prediction py = y.predict(points);
    EXPECT_EQ(px.skills, py.skills);
    ASSERT_EQ(px.outputs.rows(), py.outputs.rows());
    ASSERT_EQ(px.outputs.cols(), py.outputs.cols());
    for (Eigen::Index i = 0; i < px.outputs.rows(); ++i) {
        for (Eigen::Index j = 0; j < px.outputs.cols(); ++j) {
            EXPECT_EQ(px.outputs(i, j), py.outputs(i, j)) << "point " << i << ", output " << j;
        }
    }
}

TEST(ModelFileTest, LearnedStepModelPredictsTheStep) {
    const Model& model = step_model();
    ASSERT_EQ(model.groups.size(), 1u);
    EXPECT_EQ(model.groups[0].skills.size(), 2u);
    Eigen::MatrixXd points(4, 1);
    points << 1, 6, 13, 18;
    const Prediction prediction = model.predict(points);
    EXPECT_NEAR(prediction.outputs(0, 0), 0.0, 0.1);
    EXPECT_NEAR(prediction.outputs(1, 0), 0.0, 0.1);
    EXPECT_NEAR(prediction.outputs(2, 0), 5.0, 0.1);
    EXPECT_NEAR(prediction.outputs(3, 0), 5.0, 0.1);
}

TEST(ModelFileTest, LearnedModelRoundTripsByteForByte) {
    const Model& model = step_model();
    const std::string text = model_to_json(model);
    const Model again = model_from_json(text, kFile);
    EXPECT_EQ(model_to_json(again), text);
    EXPECT_EQ(again.input_names, model.input_names);
    EXPECT_EQ(again.output_names, model.output_names);
    EXPECT_EQ(again.training_points, model.training_points);
    EXPECT_EQ(again.options, model.options);
    ASSERT_EQ(again.groups.size(), 1u);
    EXPECT_EQ(again.groups[0].classifier.classes(), model.groups[0].classifier.classes());
    EXPECT_EQ(again.groups[0].classifier.trees(), model.groups[0].classifier.trees());
    expect_same_predictions(model, again, query_points(model, 200));
}

TEST(ModelFileTest, HandModelRoundTripsExactly) {
    const Model model = hand_model();
    const std::string text = model_to_json(model);
    const Model again = model_from_json(text, kFile);
    EXPECT_EQ(model_to_json(again), text);
    ASSERT_EQ(again.groups.size(), 2u);
    const GroupModel& group = again.groups[0];
    EXPECT_EQ(group.outputs, (std::vector<std::size_t>{0, 1}));
    ASSERT_EQ(group.skills.size(), 2u);
    EXPECT_EQ(group.skills[0].id, 4u);
    EXPECT_EQ(group.skills[1].id, 9u);
    EXPECT_EQ(group.skills[1].points, (std::vector<PointIndex>{4, 5, 6, 7}));
    for (std::size_t s = 0; s < 2; ++s) {
        for (std::size_t t = 0; t < 2; ++t) {
            const DimensionModel& x = model.groups[0].skills[s].models[t];
            const DimensionModel& y = group.skills[s].models[t];
            EXPECT_EQ(x.form.family, y.form.family);
            EXPECT_EQ(x.form.center, y.form.center);
            EXPECT_EQ(x.form.half_range, y.form.half_range);
            EXPECT_EQ(x.form.exponents, y.form.exponents);
            EXPECT_EQ(x.form.coefficients, y.form.coefficients);  // bit for bit
            EXPECT_EQ(x.complexity, y.complexity);
            EXPECT_EQ(x.max_error, y.max_error);
            EXPECT_EQ(x.active, y.active);
        }
    }
    EXPECT_EQ(again.groups[1].outputs, (std::vector<std::size_t>{2}));
    EXPECT_EQ(again.groups[1].skills[0].models[0].form.coefficients, (std::vector<double>{42.5}));
    Eigen::MatrixXd points(50, 2);
    std::mt19937 random(2);
    std::uniform_real_distribution<double> uniform(-0.5, 1.5);
    for (Eigen::Index i = 0; i < 50; ++i) points.row(i) << uniform(random), uniform(random);
    expect_same_predictions(model, again, points);
}

TEST(ModelFileTest, FileCarriesFormatVersionAndFormulas) {
    const json document = json::parse(model_to_json(hand_model()));
    EXPECT_EQ(document.at("format"), kModelFormat);
    EXPECT_EQ(document.at("version"), kModelVersion);
    const json& left = document.at("groups").at(0).at("skills").at(0);
    EXPECT_EQ(left.at("models").at(0).at("dims"), json::array({"a"}));
    EXPECT_EQ(left.at("models").at(0).at("output"), "u");
    EXPECT_TRUE(left.at("models").at(0).at("formula").is_string());
    EXPECT_EQ(document.at("groups").at(1).at("trees"), json::array());
}

// A version 1 file (before the sub-forests): main at a31e9ff learned it from the first 80 rows
// of arm-2016's training.csv with --trees 7, and predicted the first 200 rows of dev.csv with
// it into predictions.csv (core/data/arm80-v1/README.md).
std::filesystem::path version1(const std::string& name) {
    return std::filesystem::path(COCOTTE_CORE_TEST_DATA_DIR) / "arm80-v1" / name;
}

TEST(ModelFileTest, AVersion1FileIsReadAndPredictsAsBefore) {
    const Model model = load_model(version1("model.json"));
    ASSERT_EQ(model.groups.size(), 1u);
    EXPECT_EQ(model.groups[0].classifier.trees(), 7);
    const CsvTable table = read_csv(version1("predictions.csv"));
    ASSERT_EQ(table.rows.size(), 200u);
    const Eigen::MatrixXd inputs = select_columns(table, model.input_names);
    const Prediction prediction = model.predict(inputs);
    const std::size_t skill_column = table.column("model_x_y_z");
    std::set<SetId> skills_seen;
    for (std::size_t i = 0; i < table.rows.size(); ++i) {
        const auto row = static_cast<Eigen::Index>(i);
        EXPECT_EQ(prediction.skills[0][i], static_cast<SetId>(table.rows[i][skill_column]))
            << "row " << i;
        skills_seen.insert(prediction.skills[0][i]);
        for (std::size_t o = 0; o < model.output_names.size(); ++o) {
            EXPECT_DOUBLE_EQ(prediction.outputs(row, static_cast<Eigen::Index>(o)),
                             table.rows[i][table.column(model.output_names[o])])
                << "row " << i << ", " << model.output_names[o];
        }
    }
    EXPECT_GE(skills_seen.size(), 3u) << "the forest must choose between skills";
    // Written again it is a file of the current version with those trees, which predict the
    // same.
    const std::string written = model_to_json(model);
    const json document = json::parse(written);
    EXPECT_EQ(document.at("version"), kModelVersion);
    EXPECT_EQ(document.at("groups").at(0).at("trees").size(), 7u);
    EXPECT_FALSE(document.at("groups").at(0).contains("forest"));
    EXPECT_FALSE(document.at("groups").at(0).contains("forests"));
    EXPECT_EQ(model_from_json(written, "again.json").predict(inputs).skills, prediction.skills);
}

// The thread count changes how the sub-forests are trained, never the file.
TEST(ModelFileTest, TheSameFileOnAnyThreadCount) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    const Dataset data = test_support::arm_dataset();
    std::string first;
    for (unsigned threads : {1u, 2u, 4u, 0u}) {
        LearnOptions options;
        options.threads = threads;
        const std::string text = model_to_json(learn(data, options));
        if (first.empty()) {
            first = text;
            const json document = json::parse(text);
            EXPECT_EQ(document.at("groups").at(0).at("trees").size(), 100u);
        } else {
            EXPECT_EQ(text, first) << threads << " threads";
        }
    }
}

TEST(ModelFileTest, SaveAndLoad) {
    const test_support::ScratchDir directory;
    const auto path = directory.path() / "model.json";
    const Model model = hand_model();
    save_model(model, path);
    const Model loaded = load_model(path);
    EXPECT_EQ(model_to_json(loaded), model_to_json(model));
}

TEST(ModelFileTest, LoadingAMissingFileNamesIt) {
    const auto path = std::filesystem::temp_directory_path() / "cocotte-no-such-dir" / "gone.json";
    try {
        load_model(path);
        ADD_FAILURE() << "expected InputError";
    } catch (const InputError& error) {
        EXPECT_EQ(error.file(), path.string());
        EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
    }
}

// ---- Damaged files ----

// Expects model_from_json to throw InputError naming kFile and (when given) a field containing
// `field`, with a message containing `part`.
void expect_rejected(const std::string& text, const std::string& field, const std::string& part) {
    try {
        model_from_json(text, kFile);
        ADD_FAILURE() << "expected InputError for field " << field;
    } catch (const InputError& error) {
        const std::string message = error.what();
        EXPECT_EQ(error.file(), kFile);
        EXPECT_NE(message.find(kFile), std::string::npos) << message;
        if (!field.empty()) {
            EXPECT_NE(error.field().find(field), std::string::npos)
                << "field '" << error.field() << "', message: " << message;
            EXPECT_NE(message.find(field), std::string::npos) << message;
        }
        EXPECT_NE(message.find(part), std::string::npos) << message;
    } catch (const std::exception& error) {
        ADD_FAILURE() << "expected InputError, got another exception: " << error.what();
    }
}

// The hand model's JSON after `change`.
std::string damaged(const std::function<void(json&)>& change) {
    json document = json::parse(model_to_json(hand_model()));
    change(document);
    return document.dump(1);
}

json& first_form(json& document) {
    return document["groups"][0]["skills"][1]["models"][0];
}

TEST(ModelFileRejectTest, TruncatedJson) {
    const std::string text = model_to_json(hand_model());
    for (std::size_t length : {std::size_t{0}, std::size_t{1}, text.size() / 3, text.size() - 3}) {
        expect_rejected(text.substr(0, length), "", "JSON");
    }
    try {
        model_from_json(text.substr(0, text.size() / 2), kFile);
        ADD_FAILURE() << "expected InputError";
    } catch (const InputError& error) {
        EXPECT_GT(error.line(), 1u);  // the line where the text ends
    }
}

TEST(ModelFileRejectTest, NotAnObject) {
    expect_rejected("[1, 2, 3]", "format", "object");
    expect_rejected("\"cocotte-model\"", "format", "object");
}

TEST(ModelFileRejectTest, WrongFormat) {
    expect_rejected(damaged([](json& d) { d["format"] = "someone-else"; }), "format",
                    "someone-else");
    expect_rejected(damaged([](json& d) { d["format"] = 1; }), "format", "string");
    expect_rejected(damaged([](json& d) { d.erase("format"); }), "format", "missing");
}

TEST(ModelFileRejectTest, WrongVersion) {
    expect_rejected(damaged([](json& d) { d["version"] = 4; }), "version", "4");
    expect_rejected(damaged([](json& d) { d["version"] = 0; }), "version", "1 to 3");
    expect_rejected(damaged([](json& d) { d["version"] = "1"; }), "version", "unsupported");
    expect_rejected(damaged([](json& d) { d.erase("version"); }), "version", "missing");
}

TEST(ModelFileRejectTest, AVersion1FileNeedsItsForest) {
    json document = json::parse(read_text_file(version1("model.json")));
    document["groups"][0].erase("forest");
    document["groups"][0]["forests"] = json::array({"{}"});
    expect_rejected(document.dump(), "groups[0].forest", "missing");
}

TEST(ModelFileRejectTest, MissingGroups) {
    expect_rejected(damaged([](json& d) { d.erase("groups"); }), "groups", "missing");
    expect_rejected(damaged([](json& d) { d["groups"] = json::array(); }), "groups", "group");
    expect_rejected(damaged([](json& d) { d["groups"] = 3; }), "groups", "array");
}

TEST(ModelFileRejectTest, CoefficientThatIsAString) {
    expect_rejected(damaged([](json& d) { first_form(d)["coefficients"][2] = "0.25"; }),
                    "groups[0].skills[1].models[0].coefficients[2]", "number");
}

TEST(ModelFileRejectTest, CoefficientsOfTheWrongLength) {
    expect_rejected(damaged([](json& d) { first_form(d)["coefficients"].push_back(1.0); }),
                    "groups[0].skills[1].models[0].coefficients", "6");
    expect_rejected(damaged([](json& d) { first_form(d)["coefficients"].erase(0); }),
                    "groups[0].skills[1].models[0].coefficients", "6");
}

TEST(ModelFileRejectTest, DimsNameThatIsNotAnInput) {
    expect_rejected(damaged([](json& d) { first_form(d)["dims"][1] = "nosuch"; }),
                    "groups[0].skills[1].models[0].dims", "nosuch");
    // An output is not an input either.
    expect_rejected(damaged([](json& d) { first_form(d)["dims"][0] = "u"; }),
                    "groups[0].skills[1].models[0].dims", "'u'");
}

TEST(ModelFileRejectTest, DamagedTrees) {
    // hand_model()'s first group: two skills over inputs a and b, a forest of several trees.
    const auto first_tree = [](json& d) -> json& { return d["groups"][0]["trees"][0]; };
    expect_rejected(damaged([](json& d) { d["groups"][0]["trees"] = "{}"; }), "groups[0].trees",
                    "array");
    expect_rejected(damaged([&](json& d) { first_tree(d).erase("inputs"); }),
                    "groups[0].trees[0].inputs", "missing");
    expect_rejected(damaged([&](json& d) { first_tree(d)["values"] = 3; }),
                    "groups[0].trees[0].values", "array");
    expect_rejected(damaged([&](json& d) { first_tree(d)["values"].push_back(1); }),
                    "groups[0].trees[0].values", "one value per node");
    expect_rejected(damaged([&](json& d) { first_tree(d)["inputs"][0] = 2; }),
                    "groups[0].trees[0].inputs[0]", "[-1, 1]");
    expect_rejected(damaged([&](json& d) { first_tree(d)["inputs"][0] = -2; }),
                    "groups[0].trees[0].inputs[0]", "[-1, 1]");
    expect_rejected(damaged([&](json& d) { first_tree(d)["inputs"][0] = 0.5; }),
                    "groups[0].trees[0].inputs[0]", "integer");
    expect_rejected(damaged([&](json& d) { first_tree(d)["values"][0] = "0.5"; }),
                    "groups[0].trees[0].values[0]", "number");
    // The nodes must make one whole tree: a root split needs its two subtrees.
    expect_rejected(damaged([&](json& d) {
                        first_tree(d)["inputs"] = {0, -1};
                        first_tree(d)["values"] = {0.5, 0};
                    }),
                    "groups[0].trees[0]", "second child");
    expect_rejected(damaged([&](json& d) {
                        first_tree(d)["inputs"] = {-1, -1};
                        first_tree(d)["values"] = {0, 1};
                    }),
                    "groups[0].trees[0]", "after the tree's last leaf");
    expect_rejected(damaged([&](json& d) {
                        first_tree(d)["inputs"] = json::array();
                        first_tree(d)["values"] = json::array();
                    }),
                    "groups[0].trees[0]", "a node");
    // A leaf names a skill by its position in the group's skills: 2 is none of two.
    expect_rejected(damaged([&](json& d) {
                        first_tree(d)["inputs"] = {0, -1, -1};
                        first_tree(d)["values"] = {0.5, 0, 2};
                    }),
                    "groups[0].trees[0]", "node 2 is a leaf of class 2");
    expect_rejected(damaged([&](json& d) {
                        first_tree(d)["inputs"] = {-1};
                        first_tree(d)["values"] = {0.5};
                    }),
                    "groups[0].trees[0]", "class");
    // Several skills need trees to choose between them; a single-skill group has none.
    expect_rejected(damaged([](json& d) { d["groups"][0]["trees"] = json::array(); }),
                    "groups[0].trees", "forest");
    expect_rejected(damaged([](json& d) { d["groups"][1]["trees"] = d["groups"][0]["trees"]; }),
                    "groups[1].trees", "class");
    // Version 3 keeps neither "forest" nor "forests".
    expect_rejected(damaged([](json& d) {
                        d["groups"][1].erase("trees");
                        d["groups"][1]["forests"] = json::array();
                    }),
                    "groups[1].trees", "missing");
}

// A version 2 file: OpenCV's forest texts, two sub-forests over the arm's 14 inputs.
json opencv_file() {
    return json::parse(read_text_file(std::filesystem::path(COCOTTE_CORE_TEST_DATA_DIR) /
                                      "opencv-forests" / "arm300-6-trees.json"));
}

TEST(ModelFileRejectTest, GarbageOpenCvForest) {
    const auto changed = [](const std::function<void(json&)>& change) {
        json document = opencv_file();
        change(document);
        return document.dump(1);
    };
    ASSERT_NO_THROW(model_from_json(changed([](json&) {}), kFile));
    expect_rejected(changed([](json& d) { d["groups"][0]["forests"] = {"garbage"}; }),
                    "groups[0].forests", "forest");
    expect_rejected(changed([](json& d) { d["groups"][0]["forests"] = {"{}"}; }),
                    "groups[0].forests", "forest");
    expect_rejected(changed([](json& d) { d["groups"][0]["forests"] = "{}"; }), "groups[0].forests",
                    "array");
    expect_rejected(changed([](json& d) { d["groups"][0]["forests"] = {7}; }),
                    "groups[0].forests[0]", "string");
    // Several skills need a forest to choose between them.
    expect_rejected(changed([](json& d) { d["groups"][0]["forests"] = json::array(); }),
                    "groups[0].forests", "forest");
    // Version 2 keeps no "forest": a version 1 group is not read as version 2.
    expect_rejected(changed([](json& d) {
                        d["groups"][0].erase("forests");
                        d["groups"][0]["forest"] = "";
                    }),
                    "groups[0].forests", "missing");
    // The damaged one of two sub-forests is named.
    expect_rejected(changed([](json& d) {
                        std::string forest = d["groups"][0]["forests"][1];
                        d["groups"][0]["forests"][1] = forest.substr(0, forest.size() / 2);
                    }),
                    "groups[0].forests", "sub-forest 1");
}

TEST(ModelFileRejectTest, OtherDamagedFields) {
    expect_rejected(damaged([](json& d) { first_form(d)["complexity"] = 4; }),
                    "groups[0].skills[1].models[0].complexity", "degree");
    expect_rejected(damaged([](json& d) { first_form(d)["half_range"][0] = 0.0; }),
                    "groups[0].skills[1].models[0].half_range", "positive");
    expect_rejected(damaged([](json& d) {
                        first_form(d)["exponents"][1] = {0, 1};
                    }),
                    "groups[0].skills[1].models[0].exponents", "exponent");
    expect_rejected(damaged([](json& d) { d["groups"][0]["skills"][1]["id"] = 4; }),
                    "groups[0].skills[1].id", "increasing");
    expect_rejected(damaged([](json& d) { d["groups"][0]["skills"][0]["points"][0] = 8; }),
                    "groups[0].skills[0].points[0]", "8");
    expect_rejected(damaged([](json& d) { d["groups"][0]["outputs"][0] = "a"; }),
                    "groups[0].outputs", "'a'");
    expect_rejected(damaged([](json& d) { d["groups"][0]["skills"][0]["models"].erase(1); }),
                    "groups[0].skills[0].models", "one model per output");
    expect_rejected(damaged([](json& d) { first_form(d)["max_error"] = nullptr; }),
                    "groups[0].skills[1].models[0].max_error", "number");
    expect_rejected(damaged([](json& d) { d["inputs"] = json::array(); }), "inputs", "inputs");
}

// Found by fuzz_model: a number beyond a double, and a degree whose exponent tuples alone
// would take longer than anyone waits (2^31 of them in two inputs).
TEST(ModelFileRejectTest, NumberBeyondADouble) {
    std::string text = damaged([](json& d) { first_form(d)["max_error"] = 12345.5; });
    const std::size_t at = text.find("12345.5");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 7, "1e400");
    expect_rejected(text, "", "beyond the range of a double");
    try {
        model_from_json(text, kFile);
    } catch (const InputError& error) {
        const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
        EXPECT_EQ(error.line(), static_cast<std::size_t>(line)) << error.what();
    }
}

TEST(ModelFileRejectTest, DegreeFarBeyondItsExponents) {
    // Degree 65536 in the form's inputs, with the complexity to match and degree 1's exponents.
    expect_rejected(damaged([](json& d) {
                        json& form = first_form(d);
                        const int dims = static_cast<int>(form["dims"].size());
                        form["degree"] = 65536;
                        form["complexity"] = 65536 * dims + 1;
                    }),
                    "groups[0].skills[1].models[0].exponents", "exponent tuples");
}

}  // namespace
}  // namespace cocotte
