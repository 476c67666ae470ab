// The data view tells the truth: models drawn as what they predict at their sets' points,
// domains as the classifier's answer at each point, set colours distinct and lasting.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <map>
#include <string>

#include <cocotte/run/learned_run.hpp>
#include <cocotte/views/theme.hpp>
#include <cocotte/views/views.hpp>

#include "../support/datasets.hpp"
#include "../support/imgui_frame.hpp"

namespace cocotte::views {
namespace {

// A prediction within precision * (1 + 1e-9) counts as explained (README, "Tolerance"); the
// view's double evaluation gets a little more room.
constexpr double kTolerance = 1e-6;

run::LearnedRun pusher_table_run() {
    return run::learn_run(run::SceneSource{"pusher-table", {{"points", 300}, {"seed", 1}}},
                          LearnOptions{}, nullptr);
}

run::LearnedRun arm_run() {
    return run::learn_run(run::FileSource{test_support::arm_file("training.csv"),
                                          test_support::arm_file("structure.txt"),
                                          std::nullopt,
                                          {}},
                          LearnOptions{}, nullptr);
}

std::size_t input_index(const Dataset& data, const std::string& name) {
    const auto it = std::find(data.input_names.begin(), data.input_names.end(), name);
    EXPECT_NE(it, data.input_names.end()) << name;
    return static_cast<std::size_t>(it - data.input_names.begin());
}

// The output `name`'s group and its place in the group.
std::pair<std::size_t, std::size_t> output_place(const Dataset& data, const std::string& name) {
    const auto it = std::find(data.output_names.begin(), data.output_names.end(), name);
    const auto column = static_cast<std::size_t>(it - data.output_names.begin());
    for (std::size_t g = 0; g < data.groups.size(); ++g) {
        const auto& outputs = data.groups[g].outputs;
        const auto place = std::find(outputs.begin(), outputs.end(), column);
        if (place != outputs.end()) return {g, static_cast<std::size_t>(place - outputs.begin())};
    }
    ADD_FAILURE() << "output " << name << " is in no group";
    return {0, 0};
}

Frame frame_at(run::LearnedRun& run, const ViewCaches& caches, std::size_t step) {
    FrameMoment moment;
    moment.step = step;
    return make_frame(run, caches, "truth", moment);
}

// A model of the x input alone (or a constant) is a curve sampled along x over its set's x range,
// in x order, each vertex the model's value there; any other model is a tick at each of its
// set's points, the model's value from all the point's inputs, within the set's precision of the
// point's value. `kinds` counts the curves and tick sets of the last step.
struct DrawnKinds {
    std::size_t curves = 0;
    std::size_t dense = 0;  // curves of degree 2 or more
    std::size_t ticks = 0;
};
void expect_models_drawn_true(run::LearnedRun& run, const DataViewSettings& settings,
                              std::size_t group, const std::string& label, DrawnKinds& kinds) {
    const ViewCaches caches = compute_view_caches(run, group, settings);
    const Dataset& data = run.data;
    const auto column = static_cast<Eigen::Index>(data.groups[group].outputs[settings.output]);
    const auto x = static_cast<Eigen::Index>(settings.input_x);
    for (std::size_t step : {run.timeline->steps() / 2, run.timeline->steps()}) {
        const Frame frame = frame_at(run, caches, step);
        const TimelineGroupState& state = run.timeline->state().groups[group];
        const std::vector<ModelCurve> curves = model_curves(frame, settings);
        std::size_t expected = 0;
        for (const auto& [id, set] : state.sets) expected += set.points.size() > 1 ? 1 : 0;
        ASSERT_EQ(curves.size(), expected) << label << " step " << step;
        double worst = 0.0;
        kinds = {};
        for (const ModelCurve& curve : curves) {
            const TimelineSet& set = state.sets.at(curve.set);
            const Form& form = (*set.models)[settings.output].form;
            std::vector<int> off_axis;
            if (!form.family.is_constant())
                for (int k : form.family.inputs)
                    if (k != static_cast<int>(settings.input_x)) off_axis.push_back(k);
            EXPECT_EQ(curve.off_axis, off_axis) << label << " set " << curve.set;
            double low = data.inputs(static_cast<Eigen::Index>(set.points[0]), x), high = low;
            for (PointIndex p : set.points) {
                low = std::min(low, data.inputs(static_cast<Eigen::Index>(p), x));
                high = std::max(high, data.inputs(static_cast<Eigen::Index>(p), x));
                // Every point of a set is explained by its model, whichever way it is drawn.
                const auto row = static_cast<Eigen::Index>(p);
                const Eigen::MatrixXd inputs = data.inputs.row(row);
                const double error =
                    std::abs(form.evaluate(inputs)(0) - data.outputs(row, column)) /
                    data.precisions(row, column);
                EXPECT_LE(error, 1.0 + kTolerance)
                    << label << " set " << curve.set << " point " << p;
                worst = std::max(worst, error);
            }
            if (off_axis.empty() && high > low) {
                ++kinds.curves;
                EXPECT_TRUE(curve.ticks.empty()) << label << " set " << curve.set;
                ASSERT_GE(curve.vertices.size(), 2u);
                if (form.family.degree > 1) {
                    // Dense: its share of the axis's samples, whatever its point count.
                    // (The axis is the data's x range padded by 4 % on each side.)
                    const double share =
                        (high - low) /
                        (1.08 * (data.inputs.col(x).maxCoeff() - data.inputs.col(x).minCoeff()));
                    EXPECT_GE(static_cast<double>(curve.vertices.size()),
                              std::max(3.0, 0.99 * share * kModelSamplesAcrossAxis));
                    ++kinds.dense;
                }
                EXPECT_EQ(curve.vertices.front().x, low);
                EXPECT_EQ(curve.vertices.back().x, high);
                // The other inputs do not count: zeros give the same values.
                Eigen::MatrixXd at = Eigen::MatrixXd::Zero(1, data.inputs.cols());
                for (std::size_t i = 0; i < curve.vertices.size(); ++i) {
                    const ModelCurveVertex& v = curve.vertices[i];
                    if (i > 0) {
                        EXPECT_LT(curve.vertices[i - 1].x, v.x) << label << " set " << curve.set;
                    }
                    at(0, x) = v.x;
                    EXPECT_NEAR(v.y, form.evaluate(at)(0), 1e-12 * (1 + std::abs(v.y)));
                }
                continue;
            }
            ++kinds.ticks;
            EXPECT_TRUE(curve.vertices.empty()) << label << " set " << curve.set << ": no line";
            ASSERT_EQ(curve.ticks.size(), set.points.size());
            for (std::size_t i = 0; i < curve.ticks.size(); ++i) {
                const ModelTick& tick = curve.ticks[i];
                EXPECT_EQ(tick.point, set.points[i]) << "by point";
                const auto row = static_cast<Eigen::Index>(tick.point);
                const Eigen::MatrixXd inputs = data.inputs.row(row);
                EXPECT_EQ(tick.x, data.inputs(row, x));
                EXPECT_DOUBLE_EQ(tick.model, form.evaluate(inputs)(0));
                EXPECT_EQ(tick.value, data.outputs(row, column));
            }
        }
        std::cout << label << " step " << step << ": " << kinds.curves << " curves (" << kinds.dense
                  << " of degree 2 or more), " << kinds.ticks
                  << " sets of ticks, worst |prediction - value| / precision " << worst << "\n";
    }
}

TEST(ModelCurves, OnTheArmsYAgainstQ1_0AreCurvesInQ1_0AndTicksElsewhere) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    run::LearnedRun run = arm_run();
    DataViewSettings settings;
    const auto [group, output] = output_place(run.data, "y");
    settings.output = output;
    settings.input_x = input_index(run.data, "q1_0");
    DrawnKinds kinds;
    expect_models_drawn_true(run, settings, group, "arm y/q1_0", kinds);
    // The final y models: a cubic in q1_0 and constants (curves), one of degree 2 in q1_4.
    EXPECT_GE(kinds.dense, 1u);
    EXPECT_GE(kinds.curves, 2u);
    EXPECT_GE(kinds.ticks, 1u);
}

TEST(ModelCurves, OnPusherTablesDefaultProjectionAreALineAndTicks) {
    run::LearnedRun run = pusher_table_run();
    DrawnKinds kinds;
    expect_models_drawn_true(run, DataViewSettings{}, 0, "pusher-table", kinds);
    // The pushed cube's line in x_actuator; the untouched (x_initial) and fallen (x_edge) ticks.
    EXPECT_EQ(kinds.curves, 1u);
    EXPECT_EQ(kinds.ticks, 2u);
}

TEST(ModelCurves, TheLegendNamesWhatATickedModelDependsOn) {
    EXPECT_EQ(model_ticks_note({"a", "b", "c"}, {2}), "depends on c");
    EXPECT_EQ(model_ticks_note({"a", "b", "c"}, {0, 2}), "depends on a and c");
    EXPECT_EQ(model_ticks_note({"a", "b", "c", "d"}, {0, 1, 3}), "depends on a, b and d");
    EXPECT_TRUE(inputs_off_axis(Family{2, {1}}, 1).empty()) << "a curve in x";
    EXPECT_TRUE(inputs_off_axis(Family{0, {0, 2}}, 1).empty()) << "a constant";
    EXPECT_EQ(inputs_off_axis(Family{1, {0, 1, 2}}, 1), (std::vector<int>{0, 2}));
    // In the data view: each ticked set of pusher-table (2) gets its note, and the legend says
    // once what ticks are; without models drawn, neither.
    test_support::ImGuiFrame imgui;
    run::LearnedRun run = pusher_table_run();
    DataViewSettings settings;
    const ViewCaches caches = compute_view_caches(run, 0, settings);
    const auto legend_lines = [&](const DataViewSettings& s) {
        DrawRecord record;
        Frame frame = frame_at(run, caches, run.timeline->steps());
        frame.record = &record;
        draw_data_view(ImGui::GetBackgroundDrawList(), frame, s,
                       Rect{ImVec2(308, 51), ImVec2(902, 596)});
        return std::count_if(record.boxes.begin(), record.boxes.end(),
                             [](const DrawnBox& box) { return box.name == "data.legend_entry"; });
    };
    DataViewSettings no_models = settings;
    no_models.show_models = false;
    EXPECT_EQ(legend_lines(no_models), 4) << "3 sets, then a line per set";
    // Each note and the explanation take one or two lines of the narrow column.
    const auto added = legend_lines(settings) - legend_lines(no_models);
    EXPECT_GE(added, 2 + 1);
    EXPECT_LE(added, 2 * 2 + 2);
}

// What each final model of `dimension` depends on, for the log.
std::string model_inputs(const run::LearnedRun& run, std::size_t group, std::size_t dimension) {
    std::string text;
    for (const Skill& skill : run.model->groups[group].skills) {
        text += "  set " + std::to_string(skill.id) + " (" + std::to_string(skill.points.size()) +
                " points): " + skill.models[dimension].form.family.describe(run.data.input_names);
    }
    return text;
}

TEST(DefaultInputX, IsXActuatorOnPusherTable) {
    run::LearnedRun run = pusher_table_run();
    const std::size_t x = default_input_x(*run.model, 0, 0);
    std::cout << "pusher-table:" << model_inputs(run, 0, 0) << " -> " << run.data.input_names[x]
              << "\n";
    EXPECT_EQ(run.data.input_names[x], "x_actuator");
}

TEST(DefaultInputX, IsQ1_0ForTheArmsY) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    run::LearnedRun run = arm_run();
    const auto [group, output] = output_place(run.data, "y");
    const std::size_t x = default_input_x(*run.model, group, output);
    std::cout << "arm y:" << model_inputs(run, group, output) << " -> " << run.data.input_names[x]
              << "\n";
    EXPECT_EQ(run.data.input_names[x], "q1_0");
}

TEST(DefaultInputX, CountsModelsThenComplexityThenPoints) {
    Model model;
    model.input_names = {"a", "b", "c"};
    GroupModel group;
    const auto skill = [](SetId id, std::size_t points, std::vector<int> dims, int degree = 1) {
        Skill s;
        s.id = id;
        s.points.resize(points);
        DimensionModel m;
        m.form.family = Family{degree, std::move(dims)};
        m.complexity = m.form.family.complexity();
        s.models.push_back(m);
        return s;
    };
    group.skills = {skill(1, 50, {1}), skill(2, 5, {2}), skill(3, 5, {2}), skill(4, 90, {})};
    model.groups.push_back(group);
    EXPECT_EQ(default_input_x(model, 0, 0), 2u) << "two models in c beat one larger in b";
    model.groups[0].skills.pop_back();
    model.groups[0].skills.pop_back();
    EXPECT_EQ(default_input_x(model, 0, 0), 1u) << "a tie goes to the models with more points";
    model.groups[0].skills = {skill(1, 50, {1}), skill(2, 5, {2}, 3)};
    EXPECT_EQ(default_input_x(model, 0, 0), 2u) << "a tie goes to the more complex models first";
    model.groups[0].skills = {skill(1, 5, {}), skill(2, 5, {})};
    EXPECT_EQ(default_input_x(model, 0, 0), 0u) << "no input used: the first";
}

TEST(DomainMarks, AreTheClassifiersAnswerAtEachTrainingPoint) {
    test_support::ImGuiFrame imgui;
    run::LearnedRun run = pusher_table_run();
    DataViewSettings settings;  // one input on the axis, two hidden
    const ViewCaches caches = compute_view_caches(run, 0, settings);
    const Rect rect{ImVec2(0, 0), ImVec2(900, 600)};
    EXPECT_TRUE(domain_marks(frame_at(run, caches, 0), settings, rect).empty())
        << "no domains before the classifier is trained";
    const Frame frame = frame_at(run, caches, run.timeline->steps());
    const std::vector<DomainMark> marks = domain_marks(frame, settings, rect);
    ASSERT_EQ(marks.size(), run.data.size());
    const Prediction prediction = run.model->predict(run.data.inputs);
    std::size_t away_from_own_set = 0;
    for (const DomainMark& mark : marks) {
        EXPECT_EQ(mark.set, prediction.skills[0][mark.point]) << "point " << mark.point;
        const ImVec2 at = point_position(frame, settings, rect, mark.point);
        EXPECT_EQ(mark.at.x, at.x);
        EXPECT_EQ(mark.at.y, at.y);
        const auto& sets = run.timeline->state().groups[0].sets;
        const auto own = std::find_if(sets.begin(), sets.end(), [&](const auto& entry) {
            return std::binary_search(entry.second.points.begin(), entry.second.points.end(),
                                      mark.point);
        });
        if (own != sets.end() && own->first != mark.set) ++away_from_own_set;
    }
    std::cout << marks.size() << " domain marks, " << away_from_own_set
              << " where the classifier picks another skill than the point's set\n";
}

// CIELAB (D65) of an sRGB colour, for CIE76 distances.
std::array<double, 3> lab(ImU32 colour) {
    const auto linear = [](ImU32 c) {
        const double v = static_cast<double>(c & 0xFF) / 255.0;
        return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
    };
    const double r = linear(colour >> IM_COL32_R_SHIFT);
    const double g = linear(colour >> IM_COL32_G_SHIFT);
    const double b = linear(colour >> IM_COL32_B_SHIFT);
    const double x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047;
    const double y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
    const double z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
    const auto f = [](double t) {
        return t > 216.0 / 24389.0 ? std::cbrt(t) : (24389.0 / 27.0 * t + 16.0) / 116.0;
    };
    return {116.0 * f(y) - 16.0, 500.0 * (f(x) - f(y)), 200.0 * (f(y) - f(z))};
}

double delta_e(ImU32 a, ImU32 b) {
    const auto p = lab(a);
    const auto q = lab(b);
    return std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
}

// The distance every pair of sets alive at one step keeps, and the greys keep from every entry.
constexpr double kMinimumDeltaE = 20.0;

TEST(SetColours, PaletteIsFarFromItselfTheGreysAndBlack) {
    double closest = 1e9;
    for (std::size_t i = 0; i < palette_size(); ++i) {
        const ImU32 c = palette_colour(static_cast<int>(i));
        for (ImU32 grey : {theme().singleton, theme().uncoloured_set}) {
            EXPECT_GE(delta_e(c, grey), kMinimumDeltaE) << "entry " << i;
            closest = std::min(closest, delta_e(c, grey));
        }
        EXPECT_GE(lab(c)[0], 20.0) << "entry " << i << " is nearly black";
        for (std::size_t j = 0; j < i; ++j) {
            const double d = delta_e(c, palette_colour(static_cast<int>(j)));
            EXPECT_GE(d, kMinimumDeltaE) << "entries " << j << " and " << i;
            closest = std::min(closest, d);
        }
    }
    EXPECT_GE(delta_e(theme().singleton, theme().uncoloured_set), kMinimumDeltaE);
    std::cout << palette_size() << " entries, closest pair delta E (CIE76) " << closest << "\n";
}

// At every step: the coloured sets alive have distinct entries; an accepted merge keeps its
// larger parent's entry (ties: the smaller id) when that parent had one; a coloured set never
// changes colour; a set is grey only while every entry is taken.
void expect_colours_last(run::LearnedRun& run, std::size_t group, const std::string& label) {
    Timeline& timeline = *run.timeline;
    const SetColours colours = compute_set_colours(timeline.trace(), group);
    std::size_t most_sets = 0;
    std::size_t most_uncoloured = 0;
    std::size_t merges = 0;
    std::size_t inherited = 0;
    std::map<SetId, std::size_t> sizes;  // the sets alive before the step
    for (std::size_t step = 0; step <= timeline.steps(); ++step) {
        const TimelineGroupState& state = timeline.seek(step).groups[group];
        const auto colour_of = [&](SetId id) { return colours.at(id, step); };
        const auto colour_before = [&](SetId id) { return colours.at(id, step - 1); };
        if (const TraceStep* last = timeline.last_step();
            last != nullptr && last->group() == group && last->kind == TraceStep::Kind::merge &&
            last->merge.accepted) {
            ++merges;
            const SetId a = last->merge.candidate.a;
            const SetId b = last->merge.candidate.b;
            const SetId larger =
                sizes.at(a) != sizes.at(b) ? (sizes.at(a) > sizes.at(b) ? a : b) : std::min(a, b);
            if (colour_before(larger) >= 0) {
                EXPECT_EQ(colour_of(last->merge.merged), colour_before(larger))
                    << label << " step " << step;
                ++inherited;
            }
        }
        std::vector<int> used;
        std::size_t visible = 0;
        std::size_t uncoloured = 0;
        sizes.clear();
        for (const auto& [id, set] : state.sets) {
            sizes[id] = set.points.size();
            if (set.points.size() < 2) continue;
            ++visible;
            if (step > 0 && colour_before(id) >= 0) {
                EXPECT_EQ(colour_of(id), colour_before(id)) << label << " step " << step;
            }
            if (colour_of(id) < 0) {
                ++uncoloured;
                continue;
            }
            for (int other : used) {
                ASSERT_NE(other, colour_of(id)) << label << " step " << step << " set " << id;
                EXPECT_GE(delta_e(palette_colour(other), palette_colour(colour_of(id))),
                          kMinimumDeltaE);
            }
            used.push_back(colour_of(id));
        }
        // Uncoloured only while every entry is taken.
        if (uncoloured > 0) {
            EXPECT_EQ(used.size(), palette_size()) << label << " step " << step;
        }
        most_sets = std::max(most_sets, visible);
        most_uncoloured = std::max(most_uncoloured, uncoloured);
        if (step == timeline.steps()) {
            std::cout << label << ": " << timeline.steps() << " steps, at most " << most_sets
                      << " sets of 2+ points at once, at most " << most_uncoloured
                      << " of them uncoloured; at the end " << visible << " sets, " << uncoloured
                      << " uncoloured; " << inherited << " of " << merges
                      << " merges had a coloured larger parent and kept its colour\n";
        }
    }
}

TEST(SetColours, LastAndNeverCollideOnPusherTable) {
    run::LearnedRun run = pusher_table_run();
    expect_colours_last(run, 0, "pusher-table");
}

TEST(SetColours, LastAndNeverCollideOnTheArm) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    run::LearnedRun run = arm_run();
    expect_colours_last(run, 0, "arm-2016");
}

}  // namespace
}  // namespace cocotte::views
