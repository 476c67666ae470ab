// The "learned_with" record of model and trace files: written when known, read back equal,
// optional for older files, and a malformed one refused with the field named.
#include <gtest/gtest.h>

#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include <cocotte/io.hpp>
#include <cocotte/learner.hpp>
#include <cocotte/model_file.hpp>
#include <cocotte/trace.hpp>

namespace cocotte {
namespace {

using nlohmann::json;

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

LearnRecord sample_record() {
    LearnRecord record;
    record.options.distance.metric = Metric::euclidean;
    record.options.distance.use_outputs = false;
    record.options.trees = 10;
    record.options.artifact_filter = false;
    record.options.reference_fit = true;
    record.options.forest_seed = 123456789012345ULL;
    record.options.mode = LearnMode::cocotte_plus;
    record.options.forest_depth = 4;
    record.options.precision_scale = 0.97;
    record.scene = SceneRecord{"step", {{"points", 20.0}, {"seed", 3.0}, {"noise", 0.04}}};
    return record;
}

void expect_equal(const LearnRecord& a, const LearnRecord& b) {
    EXPECT_EQ(a.options.mode, b.options.mode);
    EXPECT_EQ(a.options.distance.metric, b.options.distance.metric);
    EXPECT_EQ(a.options.distance.use_outputs, b.options.distance.use_outputs);
    EXPECT_EQ(a.options.trees, b.options.trees);
    EXPECT_EQ(a.options.artifact_filter, b.options.artifact_filter);
    EXPECT_EQ(a.options.reference_fit, b.options.reference_fit);
    EXPECT_EQ(a.options.forest_seed, b.options.forest_seed);
    EXPECT_EQ(a.options.forest_depth, b.options.forest_depth);
    EXPECT_EQ(a.options.precision_scale, b.options.precision_scale);
    ASSERT_EQ(a.scene.has_value(), b.scene.has_value());
    if (a.scene) {
        EXPECT_EQ(a.scene->name, b.scene->name);
        EXPECT_EQ(a.scene->parameters, b.scene->parameters);
    }
}

struct Learned {
    Model model;
    Trace trace;
};

const Learned& learned() {
    static const Learned run = [] {
        const Dataset data = step_dataset();
        LearnOptions options;
        options.trees = 10;
        TraceRecorder recorder(data);
        Learned result{learn(data, options, &recorder), {}};
        result.trace = recorder.take();
        return result;
    }();
    return run;
}

std::string model_error(const std::string& text) {
    try {
        model_from_json(text, "m.json");
    } catch (const InputError& error) {
        return error.what();
    }
    return "";
}

TEST(LearnRecord, ModelAndTraceReadBackTheRecord) {
    Model model = learned().model;
    model.learned_with = sample_record();
    const Model again = model_from_json(model_to_json(model), "m.json");
    ASSERT_TRUE(again.learned_with.has_value());
    expect_equal(*again.learned_with, *model.learned_with);
    EXPECT_EQ(model_to_json(again), model_to_json(model));

    Trace trace = learned().trace;
    trace.learned_with = sample_record();
    trace.learned_with->scene.reset();
    const Trace back = trace_from_json(trace_to_json(trace), "t.json");
    ASSERT_TRUE(back.learned_with.has_value());
    expect_equal(*back.learned_with, *trace.learned_with);
}

TEST(LearnRecord, FilesWithoutItStillLoad) {
    const std::string text = model_to_json(learned().model);
    EXPECT_EQ(json::parse(text).count("learned_with"), 0u);
    EXPECT_FALSE(model_from_json(text, "m.json").learned_with.has_value());
    EXPECT_FALSE(
        trace_from_json(trace_to_json(learned().trace), "t.json").learned_with.has_value());
}

TEST(LearnRecord, ARecordWithoutTheModeReadsAsCocotte) {
    Model model = learned().model;
    model.learned_with = sample_record();
    json document = json::parse(model_to_json(model));
    EXPECT_EQ(document["learned_with"]["options"]["mode"], "cocotte-plus");
    document["learned_with"]["options"].erase("mode");
    const Model older = model_from_json(document.dump(), "m.json");
    ASSERT_TRUE(older.learned_with.has_value());
    EXPECT_EQ(older.learned_with->options.mode, LearnMode::cocotte);
}

TEST(LearnRecord, TheDataPrecisionIsNotWrittenAndAScaleOutOfRangeIsRefused) {
    Model model = learned().model;
    model.learned_with = sample_record();
    model.learned_with->options.precision_scale = 1.0;
    json document = json::parse(model_to_json(model));
    EXPECT_EQ(document["learned_with"]["options"].count("precision_scale"), 0u);
    const Model back = model_from_json(document.dump(), "m.json");
    ASSERT_TRUE(back.learned_with.has_value());
    EXPECT_EQ(back.learned_with->options.precision_scale, 1.0);
    document["learned_with"]["options"]["precision_scale"] = 0;
    EXPECT_NE(model_error(document.dump()).find("learned_with.options.precision_scale"),
              std::string::npos);
    document["learned_with"]["options"]["precision_scale"] = "half";
    EXPECT_NE(model_error(document.dump()).find("learned_with.options.precision_scale"),
              std::string::npos);
}

TEST(LearnRecord, TheAuthorsForestDepthIsNotWrittenAndReadsBackAsIt) {
    Model model = learned().model;
    model.learned_with = sample_record();
    model.learned_with->options.forest_depth = 0;
    json document = json::parse(model_to_json(model));
    EXPECT_EQ(document["learned_with"]["options"].count("forest_depth"), 0u);
    const Model back = model_from_json(document.dump(), "m.json");
    ASSERT_TRUE(back.learned_with.has_value());
    EXPECT_EQ(back.learned_with->options.forest_depth, 0);
    document["learned_with"]["options"]["forest_depth"] = 0;
    EXPECT_NE(model_error(document.dump()).find("learned_with.options.forest_depth"),
              std::string::npos);
}

TEST(LearnRecord, AMalformedRecordIsRefusedNamingTheField) {
    Model model = learned().model;
    model.learned_with = sample_record();
    const json good = json::parse(model_to_json(model));
    const auto damaged = [&](const std::function<void(json&)>& change) {
        json document = good;
        change(document);
        return model_error(document.dump());
    };
    EXPECT_NE(damaged([](json& d) { d["learned_with"] = 3; }).find("learned_with"),
              std::string::npos);
    EXPECT_NE(
        damaged([](json& d) { d["learned_with"].erase("options"); }).find("learned_with.options"),
        std::string::npos);
    EXPECT_NE(damaged([](json& d) {
                  d["learned_with"]["options"]["metric"] = "cosine";
              }).find("unknown metric 'cosine'"),
              std::string::npos);
    EXPECT_NE(damaged([](json& d) {
                  d["learned_with"]["options"]["mode"] = "cocotte++";
              }).find("learned_with.options.mode"),
              std::string::npos);
    EXPECT_NE(damaged([](json& d) {
                  d["learned_with"]["options"]["trees"] = 0;
              }).find("learned_with.options.trees"),
              std::string::npos);
    EXPECT_NE(damaged([](json& d) {
                  d["learned_with"]["options"]["forest_seed"] = -1;
              }).find("learned_with.options.forest_seed"),
              std::string::npos);
    EXPECT_NE(damaged([](json& d) {
                  d["learned_with"]["options"]["reference_fit"] = "yes";
              }).find("learned_with.options.reference_fit"),
              std::string::npos);
    EXPECT_NE(damaged([](json& d) {
                  d["learned_with"]["scene"]["parameters"]["points"] = "x";
              }).find("learned_with.scene.parameters.points"),
              std::string::npos);
    EXPECT_EQ(damaged([](json&) {}), "");
}

}  // namespace
}  // namespace cocotte
