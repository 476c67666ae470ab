// What a set stores is the Chebyshev (minimax) fit of its family over its points: after every
// accepted merge and dissolution in the trace file, and in the model file. The search may keep a
// part's function to decide a merge; that function explains the union but can sit at the edge
// of the precision band, and predicting with it off the training points misses.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <cocotte/explained.hpp>
#include <cocotte/learner.hpp>
#include <cocotte/model_file.hpp>
#include <cocotte/phase.hpp>
#include <cocotte/trace.hpp>

#include "../support/datasets.hpp"
#include "rule_helpers.hpp"

namespace cocotte {
namespace {

// A stored model's largest normalised error may exceed the independent optimum by this share
// (GLPK's tolerances are 1e-7 on the scaled LP; two vertex solutions agree far closer), plus
// this much for an optimum of 0. The kept functions this guards against were 0.94 against 0.67.
constexpr double kRelativeTolerance = 1e-6;
constexpr double kAbsoluteTolerance = 1e-9;

double max_error_of(const Form& form, const Dataset& data, std::size_t output,
                    const std::vector<PointIndex>& points) {
    double worst = 0.0;
    for (PointIndex p : points) {
        worst =
            std::max(worst, normalised_error(form.evaluate(data.input_row(p).data()),
                                             data.outputs(p, output), data.precisions(p, output)));
    }
    return worst;
}

// The least largest normalised error `family` allows on `points`, solved apart from the
// learner's path: one LP on every point from scratch, no seeds, no active set.
double least_max_error(const Dataset& data, std::size_t output,
                       const std::vector<PointIndex>& points, const Family& family) {
    const FitContext all_points{make_glpk_backend(), true, nullptr};
    const FitResult fit = fit_family(data, output, points, family, {}, FitGoal::best, all_points);
    EXPECT_NE(fit.status, FitResult::Status::failed) << fit.failure;
    return max_error_of(fit.form, data, output, points);
}

struct Checked {
    std::size_t models = 0;
    std::size_t sets_of_several_points = 0;
};

void expect_chebyshev(const Dataset& data, const OutputGroup& group,
                      const std::vector<PointIndex>& points,
                      const std::vector<DimensionModel>& models, const std::string& where,
                      Checked& checked) {
    ASSERT_EQ(models.size(), group.outputs.size()) << where;
    if (points.size() > 1) ++checked.sets_of_several_points;
    for (std::size_t t = 0; t < models.size(); ++t) {
        const std::size_t output = group.outputs[t];
        const DimensionModel& model = models[t];
        const double stored = max_error_of(model.form, data, output, points);
        const double least = least_max_error(data, output, points, model.form.family);
        EXPECT_LE(stored, least * (1.0 + kRelativeTolerance) + kAbsoluteTolerance)
            << where << ", output " << data.output_names[output] << ", "
            << model.form.family.describe(data.input_names) << " on " << points.size() << " points";
        // The recorded error is the stored function's own.
        EXPECT_NEAR(model.max_error, stored, 1e-9) << where << ", output " << t;
        EXPECT_EQ(model.complexity, model.form.family.complexity()) << where;
        ++checked.models;
    }
}

// Replays the trace file's steps, keeping every set's points, and checks every model a step
// stores against the optimum of its family on the set's points at that step. In batches an
// opened old merge gives its two sets back and a validated one takes them again.
Checked check_trace(const Dataset& data, const Trace& trace) {
    Checked checked;
    std::size_t current_group = trace.groups.size();
    std::map<SetId, std::vector<PointIndex>> sets;
    std::map<SetId, std::pair<SetId, SetId>> merged_from;  // every merge, by the set it made
    std::map<SetId, std::vector<PointIndex>> made;         // and that set's points
    const auto points_of = [&](SetId id) {
        const auto found = made.find(id);
        return found == made.end() ? std::vector<PointIndex>{id} : found->second;
    };
    for (std::size_t s = 0; s < trace.steps.size(); ++s) {
        const TraceStep& step = trace.steps[s];
        if (step.group() != current_group) {
            current_group = step.group();
            sets.clear();
            merged_from.clear();
            made.clear();
            for (PointIndex p = 0; p < data.size(); ++p) sets[p] = {p};
        }
        const OutputGroup& group = data.groups.at(current_group);
        const std::string where = "step " + std::to_string(s);
        if (step.kind == TraceStep::Kind::rollback) {
            const RollbackStep& r = step.rollback;
            if (r.kind == RollbackStep::Kind::opened) {
                sets.erase(r.node);
                for (SetId child : {merged_from.at(r.node).first, merged_from.at(r.node).second}) {
                    sets[child] = points_of(child);
                }
            } else if (r.kind == RollbackStep::Kind::validated) {
                sets.erase(merged_from.at(r.node).first);
                sets.erase(merged_from.at(r.node).second);
                sets[r.node] = points_of(r.node);
            }
        } else if (step.kind == TraceStep::Kind::merge && step.merge.accepted) {
            const MergeAttempt& m = step.merge;
            auto points = sorted_union(sets.at(m.candidate.a), sets.at(m.candidate.b));
            sets.erase(m.candidate.a);
            sets.erase(m.candidate.b);
            expect_chebyshev(data, group, points, m.models, where + " (merge)", checked);
            merged_from[m.merged] = {m.candidate.a, m.candidate.b};
            made[m.merged] = points;
            sets[m.merged] = std::move(points);
        } else if (step.kind == TraceStep::Kind::artifact && step.artifact.dissolved) {
            const ArtifactAttempt& a = step.artifact;
            sets.erase(a.set);
            for (const auto& [p, target] : a.moves) {
                auto& points = sets.at(target);
                points.insert(std::upper_bound(points.begin(), points.end(), p), p);
            }
            for (const auto& [id, models] : a.updated) {
                expect_chebyshev(data, group, sets.at(id), models,
                                 where + " (dissolution, set " + std::to_string(id) + ")", checked);
            }
        }
    }
    return checked;
}

void expect_skills_chebyshev(const Dataset& data, const Model& learned) {
    const Model model = model_from_json(model_to_json(learned), "memory");
    Checked in_model;
    for (std::size_t g = 0; g < model.groups.size(); ++g) {
        for (const Skill& skill : model.groups[g].skills) {
            expect_chebyshev(data, data.groups[g], skill.points, skill.models,
                             "skill " + std::to_string(skill.id), in_model);
        }
    }
    EXPECT_GT(in_model.sets_of_several_points, 0u);
}

// Learns `data` (in `batches` batches) with a trace, then checks the trace and the model as
// their files hold them. Learned again without an observer, a set's stored fit is made only
// once something reads it: the same model all the same, from fewer LPs.
void expect_every_stored_model_is_chebyshev(const Dataset& data, const std::string& name,
                                            std::size_t batches = 1) {
    SCOPED_TRACE(name + ", " + std::to_string(batches) + " batches");
    LearnOptions options;
    options.trees = 5;
    options.batches.count = batches;
    TraceRecorder recorder(data);
    LearnStats traced_stats;
    const Model learned = learn(data, options, &recorder, &traced_stats);
    const Trace trace = trace_from_json(trace_to_json(recorder.trace()), "memory");
    const Checked in_trace = check_trace(data, trace);
    EXPECT_GT(in_trace.sets_of_several_points, 0u);
    expect_skills_chebyshev(data, learned);

    LearnStats unobserved_stats;
    const Model unobserved = learn(data, options, nullptr, &unobserved_stats);
    EXPECT_EQ(model_to_json(unobserved), model_to_json(learned));
    expect_skills_chebyshev(data, unobserved);
    EXPECT_LT(unobserved_stats.lp_solves, traced_stats.lp_solves);
}

// Two inputs, three pieces (a constant, a plane, a quadratic), noise of half the precision: the
// merges keep part functions of every degree the search reaches.
Dataset three_pieces(std::size_t points, std::uint64_t seed) {
    std::mt19937_64 random(seed);
    const auto uniform = [&] { return static_cast<double>(random() >> 11) * 0x1.0p-53; };
    std::vector<double> u, v, y;
    for (std::size_t i = 0; i < points; ++i) {
        u.push_back(uniform());
        v.push_back(uniform());
        const double clean =
            u.back() < 0.3 ? 0.2
                           : (v.back() > 0.5 ? u.back() * u.back() + v.back() : 1.0 - u.back());
        y.push_back(clean + (uniform() - 0.5) * 0.01);
    }
    return rules::columns({u, v}, {y}, 0.01);
}

TEST(StoredFits, EveryModelOfTheStepFunctionIsItsFamilysChebyshevFit) {
    expect_every_stored_model_is_chebyshev(test_support::step_dataset(), "step");
}

TEST(StoredFits, EveryModelOfThreePiecesInTwoInputsIsItsFamilysChebyshevFit) {
    expect_every_stored_model_is_chebyshev(three_pieces(200, 3), "three pieces, seed 3");
}

TEST(StoredFits, EveryModelOfTheArmDataIsItsFamilysChebyshevFit) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    expect_every_stored_model_is_chebyshev(test_support::arm_dataset(), "arm-2016");
}

// In batches the merge history keeps a set's fit once made; a kept or replayed set reads it.
TEST(StoredFits, EveryModelOfThreePiecesInBatchesIsItsFamilysChebyshevFit) {
    expect_every_stored_model_is_chebyshev(three_pieces(200, 3), "three pieces, seed 3", 4);
}

TEST(StoredFits, EveryModelOfTheArmDataInBatchesIsItsFamilysChebyshevFit) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    expect_every_stored_model_is_chebyshev(test_support::arm_dataset(), "arm-2016", 10);
}

// An observer that does not record merge models (the CLI's progress, --batch-models) gets the
// lazy path too: each batch's model is made of fits, and equals the traced run's.
class BatchModelsOnly final : public LearnObserver {
  public:
    bool records_merge_models() override { return false; }
    bool wants_batch_models() override { return true; }
    void batch_model(std::size_t, const Model& model) override {
        models.push_back(model_to_json(model));
    }
    std::vector<std::string> models;
};

// Records merge models (the default): every fit is made at its merge.
class EveryFitAtOnce final : public LearnObserver {
  public:
    bool wants_batch_models() override { return true; }
    void batch_model(std::size_t, const Model& model) override {
        models.push_back(model_to_json(model));
    }
    std::vector<std::string> models;
};

TEST(StoredFits, BatchModelsWithoutATraceAreTheTracedRunsAndChebyshevFits) {
    const Dataset data = three_pieces(200, 3);
    LearnOptions options;
    options.trees = 5;
    options.batches.count = 4;
    BatchModelsOnly lazy;
    const Model lazy_model = learn(data, options, &lazy);
    EveryFitAtOnce eager;
    const Model eager_model = learn(data, options, &eager);
    ASSERT_EQ(lazy.models.size(), 3u);
    EXPECT_EQ(lazy.models, eager.models);
    EXPECT_EQ(model_to_json(lazy_model), model_to_json(eager_model));
    for (const std::string& text : lazy.models) {
        expect_skills_chebyshev(data, model_from_json(text, "memory"));
    }
}

TEST(StoredFits, ASetThatTakesAnArtifactsPointStoresTheChebyshevFitOfItsNewPoints) {
    // Set 1: y = 0 at x = 0..4; set 2 (the artifact): y = 0.5 at x = 5; set 3: y = 10 at
    // x = 6..10; precision 0.5. Set 1's constant 0 takes point 5 at the edge of its precision,
    // which decides the dissolution; the set then stores 0.25, half a precision from each.
    std::vector<double> x, y;
    for (int i = 0; i <= 10; ++i) {
        x.push_back(i);
        y.push_back(i < 5 ? 0.0 : (i == 5 ? 0.5 : 10.0));
    }
    const Dataset data = rules::columns({x}, {y}, 0.5);
    Partition partition;
    for (const auto& [id, points] : std::vector<std::pair<SetId, std::vector<PointIndex>>>{
             {1, rules::range(0, 5)}, {2, {5}}, {3, rules::range(6, 11)}}) {
        partition.emplace(id, PointSet{id, points, {rules::fitted_model(data, points, Family{})}});
    }
    const PointDistance distance(data, data.groups[0], DistanceOptions{});
    const FitContext fit = rules::glpk();
    LearnStats stats;
    std::size_t steps = 0;
    TraceRecorder recorder(data);
    PhaseContext context{data,  0,   data.groups[0], distance, fit, &recorder,
                         stats, 100, steps,          1000};
    remove_artifacts(context, partition, true);

    ASSERT_EQ(partition.size(), 2u);
    const PointSet& grown = partition.at(1);
    ASSERT_EQ(grown.points, rules::range(0, 6));
    EXPECT_NEAR(grown.models[0].form.coefficients.at(0), 0.25, 1e-9);
    EXPECT_NEAR(grown.models[0].max_error, 0.5, 1e-9);
    Checked checked;
    expect_chebyshev(data, data.groups[0], grown.points, grown.models, "set 1", checked);
    ASSERT_EQ(stats.artifacts_dissolved, 1u);
    const auto dissolved = std::find_if(
        recorder.trace().steps.begin(), recorder.trace().steps.end(), [](const TraceStep& step) {
            return step.kind == TraceStep::Kind::artifact && step.artifact.dissolved;
        });
    ASSERT_NE(dissolved, recorder.trace().steps.end());
    ASSERT_EQ(dissolved->artifact.updated.size(), 1u);
    EXPECT_EQ(dissolved->artifact.updated[0].first, 1u);
    expect_chebyshev(data, data.groups[0], grown.points, dissolved->artifact.updated[0].second,
                     "the trace's set 1", checked);
}

}  // namespace
}  // namespace cocotte
