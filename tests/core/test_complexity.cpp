// Tests of the union search: the merge rule comp(A u B) <= comp(A) + comp(B) on every dimension.
#include <cocotte/complexity.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <cocotte/explained.hpp>
#include <cocotte/partition.hpp>

namespace cocotte {
namespace {

// Columns given as vectors: inputs x outputs, one output group holding every output.
Dataset make_data(const std::vector<std::string>& input_names,
                  const std::vector<std::vector<double>>& inputs,
                  const std::vector<std::string>& output_names,
                  const std::vector<std::vector<double>>& outputs, double precision) {
    Dataset data;
    data.input_names = input_names;
    data.output_names = output_names;
    OutputGroup group;
    for (std::size_t k = 0; k < output_names.size(); ++k) group.outputs.push_back(k);
    data.groups = {group};
    const auto n = static_cast<Eigen::Index>(inputs.front().size());
    data.inputs.resize(n, static_cast<Eigen::Index>(inputs.size()));
    data.outputs.resize(n, static_cast<Eigen::Index>(outputs.size()));
    data.precisions =
        Eigen::MatrixXd::Constant(n, static_cast<Eigen::Index>(outputs.size()), precision);
    for (Eigen::Index i = 0; i < n; ++i) {
        for (std::size_t c = 0; c < inputs.size(); ++c) data.inputs(i, c) = inputs[c][i];
        for (std::size_t c = 0; c < outputs.size(); ++c) data.outputs(i, c) = outputs[c][i];
    }
    data.validate();
    return data;
}

FitContext glpk() {
    return FitContext{make_glpk_backend(), false, nullptr};
}

// A set with its points and models, owning what a SetView points to.
struct TestSet {
    std::vector<PointIndex> points;
    std::vector<DimensionModel> models;
    SetView view() const { return SetView{&points, &models}; }
};

TestSet singleton(const Dataset& data, PointIndex p) {
    return TestSet{{p}, singleton_models(data, data.groups[0], p)};
}

// A set whose model on every dimension is the optimum fit of the given family (which must
// explain it).
TestSet fitted_set(const Dataset& data, std::vector<PointIndex> points,
                   const std::vector<Family>& families) {
    TestSet set;
    set.points = std::move(points);
    for (std::size_t t = 0; t < families.size(); ++t) {
        const FitResult fit = fit_family(data, data.groups[0].outputs[t], set.points, families[t],
                                         {}, FitGoal::optimum, glpk());
        EXPECT_EQ(fit.status, FitResult::Status::explains)
            << families[t].describe(data.input_names);
        set.models.push_back(
            DimensionModel{fit.form, families[t].complexity(), fit.max_error, fit.active});
    }
    return set;
}

UnionOutcome merge(const Dataset& data, const TestSet& a, const TestSet& b,
                   const FitContext& context = glpk()) {
    return search_union(data, data.groups[0], a.view(), b.view(), sorted_union(a.points, b.points),
                        context);
}

// Every union point within precision of the union's model, on every dimension.
void expect_explains(const Dataset& data, const UnionOutcome& outcome,
                     const std::vector<PointIndex>& points) {
    ASSERT_EQ(outcome.models.size(), data.groups[0].outputs.size());
    for (std::size_t t = 0; t < outcome.models.size(); ++t) {
        const std::size_t output = data.groups[0].outputs[t];
        for (PointIndex p : points) {
            const double error =
                normalised_error(outcome.models[t].form.evaluate(data.input_row(p).data()),
                                 data.outputs(p, output), data.precisions(p, output));
            EXPECT_TRUE(explains(error)) << "dimension " << t << ", point " << p << ": " << error;
        }
    }
}

std::vector<PointIndex> range(PointIndex first, PointIndex last) {
    std::vector<PointIndex> out;
    for (PointIndex p = first; p < last; ++p) out.push_back(p);
    return out;
}

TEST(SingletonModelsTest, OneConstantPerOutput) {
    const Dataset data = make_data({"x"}, {{0.0, 1.0}}, {"u", "v"}, {{3.0, 4.0}, {-1.0, 2.5}}, 0.1);
    const auto models = singleton_models(data, data.groups[0], 1);
    ASSERT_EQ(models.size(), 2u);
    const double x[] = {17.0};
    EXPECT_DOUBLE_EQ(models[0].form.evaluate(x), 4.0);
    EXPECT_DOUBLE_EQ(models[1].form.evaluate(x), 2.5);
    for (const auto& model : models) {
        EXPECT_EQ(model.complexity, 1);
        EXPECT_TRUE(model.form.family.is_constant());
        EXPECT_EQ(model.active, (std::vector<PointIndex>{1}));
        EXPECT_DOUBLE_EQ(model.max_error, 0.0);
    }
}

TEST(SearchUnionTest, EqualSingletonsMergeAtComplexityOne) {
    const Dataset data = make_data({"x"}, {{0.0, 1.0}}, {"y"}, {{5.0, 5.0}}, 0.1);
    const auto a = singleton(data, 0), b = singleton(data, 1);
    const UnionOutcome outcome = merge(data, a, b);
    ASSERT_TRUE(outcome.mergeable);
    EXPECT_EQ(outcome.complexities, (std::vector{UnionComplexity::explained_at(1)}));
    EXPECT_EQ(outcome.budgets, (std::vector<int>{2}));
    EXPECT_EQ(outcome.models[0].complexity, 1);
    EXPECT_TRUE(outcome.models[0].form.family.is_constant());
    const double x[] = {0.5};
    EXPECT_NEAR(outcome.models[0].form.evaluate(x), 5.0, 1e-9);
    EXPECT_EQ(outcome.failed_fits, 0u);
}

TEST(SearchUnionTest, DifferentSingletonsMergeIntoALine) {
    const Dataset data = make_data({"x"}, {{0.0, 1.0}}, {"y"}, {{0.0, 3.0}}, 0.1);
    const UnionOutcome outcome = merge(data, singleton(data, 0), singleton(data, 1));
    ASSERT_TRUE(outcome.mergeable);
    EXPECT_EQ(outcome.complexities, (std::vector{UnionComplexity::explained_at(2)}));
    EXPECT_EQ(outcome.models[0].complexity, 2);
    EXPECT_EQ(outcome.models[0].form.family, (Family{1, {0}}));
    for (double x : {0.0, 0.5, 1.0, 2.0}) {
        const double input[] = {x};
        EXPECT_NEAR(outcome.models[0].form.evaluate(input), 3.0 * x, 1e-6) << x;
    }
    EXPECT_NEAR(outcome.models[0].max_error, 0.0, 1e-6);
}

TEST(SearchUnionTest, DifferentOutputsAtTheSameInputCannotMerge) {
    // No input varies on the union: only a constant is possible, and it misses by 10 precisions.
    const Dataset data = make_data({"x"}, {{1.0, 1.0}}, {"y"}, {{0.0, 2.0}}, 0.1);
    const UnionOutcome outcome = merge(data, singleton(data, 0), singleton(data, 1));
    EXPECT_FALSE(outcome.mergeable);
    EXPECT_EQ(outcome.complexities, (std::vector{UnionComplexity::unexplained()}));
    EXPECT_EQ(outcome.budgets, (std::vector<int>{2}));
    EXPECT_EQ(outcome.failed_fits, 0u);
}

TEST(SearchUnionTest, TwoLevelsOfAStepCannotMerge) {
    // Ten points at y = 0 (x = 0..9) and ten at y = 10 (x = 10..19): a line cannot do it.
    std::vector<double> x, y;
    for (int i = 0; i < 20; ++i) {
        x.push_back(i);
        y.push_back(i < 10 ? 0.0 : 10.0);
    }
    const Dataset data = make_data({"x"}, {x}, {"y"}, {y}, 0.1);
    const TestSet low = fitted_set(data, range(0, 10), {Family{}});
    const TestSet high = fitted_set(data, range(10, 20), {Family{}});
    const UnionOutcome outcome = merge(data, low, high);
    EXPECT_FALSE(outcome.mergeable);
    EXPECT_EQ(outcome.complexities, (std::vector{UnionComplexity::unexplained()}));
    EXPECT_EQ(outcome.budgets, (std::vector<int>{2}));
    // Two points, one on each side, can merge into a line.
    const UnionOutcome pair = merge(data, singleton(data, 9), singleton(data, 10));
    EXPECT_TRUE(pair.mergeable);
    EXPECT_EQ(pair.complexities, (std::vector{UnionComplexity::explained_at(2)}));
}

TEST(SearchUnionTest, LinesOnAParabolaMergeIntoAQuadratic) {
    // y = x^2 at x = 0, 1 (line y = x) and x = 2, 3 (line y = 5x - 6): the union is degree 2.
    const Dataset data =
        make_data({"x"}, {{0.0, 1.0, 2.0, 3.0}}, {"y"}, {{0.0, 1.0, 4.0, 9.0}}, 0.01);
    const TestSet a = fitted_set(data, {0, 1}, {Family{1, {0}}});
    const TestSet b = fitted_set(data, {2, 3}, {Family{1, {0}}});
    const UnionOutcome outcome = merge(data, a, b);
    ASSERT_TRUE(outcome.mergeable);
    EXPECT_EQ(outcome.budgets, (std::vector<int>{4}));
    EXPECT_EQ(outcome.complexities,
              (std::vector{UnionComplexity::explained_at(3)}));  // not the cubic within budget
    EXPECT_EQ(outcome.models[0].form.family, (Family{2, {0}}));
    const double at[] = {4.0};
    EXPECT_NEAR(outcome.models[0].form.evaluate(at), 16.0, 1e-6);
    expect_explains(data, outcome, {0, 1, 2, 3});
    EXPECT_FALSE(outcome.models[0].active.empty());
}

TEST(SearchUnionTest, HalvesOfAQuadraticMergeAtDegreeTwo) {
    std::mt19937 random(5);
    std::uniform_real_distribution<double> noise(-0.009, 0.009);
    std::vector<double> x, y;
    for (int i = 0; i < 16; ++i) {
        const double v = -1.0 + 2.0 * i / 15.0;
        x.push_back(v);
        y.push_back(1.0 + 2.0 * v - 3.0 * v * v + noise(random));
    }
    const Dataset data = make_data({"x"}, {x}, {"y"}, {y}, 0.01);
    // Each half is truly quadratic: a line cannot explain it.
    for (const auto& half : {range(0, 8), range(8, 16)}) {
        EXPECT_EQ(fit_family(data, 0, half, Family{1, {0}}, {}, FitGoal::decide, glpk()).status,
                  FitResult::Status::cannot_explain);
    }
    const TestSet a = fitted_set(data, range(0, 8), {Family{2, {0}}});
    const TestSet b = fitted_set(data, range(8, 16), {Family{2, {0}}});
    const UnionOutcome outcome = merge(data, a, b);
    ASSERT_TRUE(outcome.mergeable);
    EXPECT_EQ(outcome.budgets, (std::vector<int>{6}));
    EXPECT_EQ(outcome.complexities, (std::vector{UnionComplexity::explained_at(3)}));
    EXPECT_EQ(outcome.models[0].complexity, 3);
    EXPECT_EQ(outcome.models[0].form.family, (Family{2, {0}}));
    expect_explains(data, outcome, range(0, 16));
}

TEST(SearchUnionTest, ConstantInputIsIgnored) {
    // Input "k" is 7 everywhere: the union's line uses "x" only.
    const Dataset data = make_data({"k", "x"}, {{7.0, 7.0}, {0.0, 2.0}}, {"y"}, {{1.0, 5.0}}, 0.1);
    const UnionOutcome outcome = merge(data, singleton(data, 0), singleton(data, 1));
    ASSERT_TRUE(outcome.mergeable);
    EXPECT_EQ(outcome.complexities, (std::vector{UnionComplexity::explained_at(2)}));
    EXPECT_EQ(outcome.models[0].form.family, (Family{1, {1}}));
    const double at[] = {-100.0, 1.0};  // k's value must not matter
    EXPECT_NEAR(outcome.models[0].form.evaluate(at), 3.0, 1e-6);
}

TEST(SearchUnionTest, IrrelevantVaryingInputIsNotAdded) {
    // y = 2x exactly; "z" varies but carries nothing. The union is degree 1 in x alone.
    std::mt19937 random(9);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    std::vector<double> x, z, y;
    for (int i = 0; i < 12; ++i) {
        x.push_back(i);
        z.push_back(uniform(random));
        y.push_back(2.0 * i);
    }
    const Dataset data = make_data({"x", "z"}, {x, z}, {"y"}, {y}, 0.05);
    const TestSet a = fitted_set(data, range(0, 6), {Family{1, {0}}});
    const TestSet b = fitted_set(data, range(6, 12), {Family{1, {0}}});
    const UnionOutcome outcome = merge(data, a, b);
    ASSERT_TRUE(outcome.mergeable);
    EXPECT_EQ(outcome.complexities, (std::vector{UnionComplexity::explained_at(2)}));
    EXPECT_EQ(outcome.models[0].form.family, (Family{1, {0}}));
}

TEST(SearchUnionTest, MergeRuleHoldsOnEveryDimension) {
    // u: equal for both points; v: 0 and 3 along x. Both dimensions merge.
    const Dataset data = make_data({"x"}, {{0.0, 1.0}}, {"u", "v"}, {{2.0, 2.0}, {0.0, 3.0}}, 0.1);
    const UnionOutcome outcome = merge(data, singleton(data, 0), singleton(data, 1));
    ASSERT_TRUE(outcome.mergeable);
    EXPECT_EQ(outcome.complexities,
              (std::vector{UnionComplexity::explained_at(1), UnionComplexity::explained_at(2)}));
    EXPECT_EQ(outcome.budgets, (std::vector<int>{2, 2}));
    ASSERT_EQ(outcome.models.size(), 2u);
    EXPECT_TRUE(outcome.models[0].form.family.is_constant());
    EXPECT_EQ(outcome.models[1].form.family, (Family{1, {0}}));
    expect_explains(data, outcome, {0, 1});
}

TEST(SearchUnionTest, OneFailingDimensionRefusesTheMerge) {
    // 10 points per side of a step on "v"; "u" is the same constant everywhere.
    std::vector<double> x, u, v;
    for (int i = 0; i < 20; ++i) {
        x.push_back(i);
        u.push_back(1.0);
        v.push_back(i < 10 ? 0.0 : 10.0);
    }
    for (bool step_first : {false, true}) {
        const Dataset data = step_first ? make_data({"x"}, {x}, {"v", "u"}, {v, u}, 0.1)
                                        : make_data({"x"}, {x}, {"u", "v"}, {u, v}, 0.1);
        const TestSet low = fitted_set(data, range(0, 10), {Family{}, Family{}});
        const TestSet high = fitted_set(data, range(10, 20), {Family{}, Family{}});
        const UnionOutcome outcome = merge(data, low, high);
        EXPECT_FALSE(outcome.mergeable) << "step first: " << step_first;
        const std::size_t step = step_first ? 0 : 1;
        ASSERT_EQ(outcome.complexities.size(), 2u);
        EXPECT_EQ(outcome.complexities[step], UnionComplexity::unexplained())
            << "step first: " << step_first;
        EXPECT_EQ(outcome.budgets[step], 2) << "step first: " << step_first;
        // Alone, the constant dimension would merge.
        const Dataset constant_only = make_data({"x"}, {x}, {"u"}, {u}, 0.1);
        const UnionOutcome alone =
            merge(constant_only, fitted_set(constant_only, range(0, 10), {Family{}}),
                  fitted_set(constant_only, range(10, 20), {Family{}}));
        EXPECT_TRUE(alone.mergeable);
    }
}

TEST(SearchUnionTest, RefusalStillReportsEveryDimensionsBudget) {
    // The step is on the first dimension; the second (a constant everywhere) fits in budget.
    std::vector<double> x, u, v;
    for (int i = 0; i < 20; ++i) {
        x.push_back(i);
        u.push_back(1.0);
        v.push_back(i < 10 ? 0.0 : 10.0);
    }
    const Dataset data = make_data({"x"}, {x}, {"v", "u"}, {v, u}, 0.1);
    const TestSet low = fitted_set(data, range(0, 10), {Family{}, Family{}});
    const TestSet high = fitted_set(data, range(10, 20), {Family{}, Family{}});
    const UnionOutcome outcome = merge(data, low, high);
    EXPECT_FALSE(outcome.mergeable);
    EXPECT_EQ(outcome.budgets, (std::vector<int>{2, 2}));
    // The first dimension refused; the second was not searched.
    EXPECT_EQ(outcome.complexities,
              (std::vector{UnionComplexity::unexplained(), UnionComplexity{}}));
}

TEST(SearchUnionTest, UnionExplainedBelowThePartsComplexityIsMerged) {
    // A: four points on the plane y = x + z, modelled by the cubic in x through them
    // (complexity 4: valid, but not the least, as the candidate-dimension heuristic can leave
    // it). B: a fifth point on the same plane, off A's cubic. The union is explained by the
    // plane (complexity 3 <= budget 5), so the merge rule holds.
    const Dataset data =
        make_data({"x", "z"}, {{0.0, 1.0, 2.0, 3.0, 4.0}, {0.0, 1.0, 0.0, 1.0, 0.0}}, {"y"},
                  {{0.0, 2.0, 2.0, 4.0, 4.0}}, 0.01);
    const TestSet a = fitted_set(data, {0, 1, 2, 3}, {Family{3, {0}}});
    const TestSet b = singleton(data, 4);
    // Preconditions: neither part's function explains the other part, and the plane does
    // explain the union.
    const double at_b[] = {4.0, 0.0};
    ASSERT_GT(std::abs(a.models[0].form.evaluate(at_b) - 4.0), 1.0);
    ASSERT_EQ(
        fit_family(data, 0, {0, 1, 2, 3, 4}, Family{1, {0, 1}}, {}, FitGoal::decide, glpk()).status,
        FitResult::Status::explains);
    const UnionOutcome outcome = merge(data, a, b);
    EXPECT_EQ(outcome.failed_fits, 0u);
    ASSERT_TRUE(outcome.mergeable) << "complexity reported: " << outcome.complexities[0].complexity;
    EXPECT_EQ(outcome.complexities[0].outcome, UnionComplexity::Outcome::explained);
    EXPECT_LE(outcome.complexities[0].complexity, 4);
    expect_explains(data, outcome, {0, 1, 2, 3, 4});
}

TEST(SearchUnionTest, UnionIsAtLeastAsComplexAsEitherPart) {
    // A is a line (complexity 2) and B a point on it: the union keeps complexity 2.
    const Dataset data =
        make_data({"x"}, {{0.0, 1.0, 2.0, 3.0}}, {"y"}, {{1.0, 2.0, 3.0, 4.0}}, 0.1);
    const TestSet a = fitted_set(data, {0, 1, 2}, {Family{1, {0}}});
    const UnionOutcome outcome = merge(data, a, singleton(data, 3));
    ASSERT_TRUE(outcome.mergeable);
    EXPECT_EQ(outcome.complexities, (std::vector{UnionComplexity::explained_at(2)}));
    EXPECT_EQ(outcome.budgets, (std::vector<int>{3}));
    EXPECT_EQ(outcome.models[0].form.family, (Family{1, {0}}));
    expect_explains(data, outcome, {0, 1, 2, 3});
}

void expect_same_models(const std::vector<DimensionModel>& x,
                        const std::vector<DimensionModel>& y) {
    ASSERT_EQ(x.size(), y.size());
    for (std::size_t t = 0; t < x.size(); ++t) {
        EXPECT_EQ(x[t].complexity, y[t].complexity);
        EXPECT_EQ(x[t].max_error, y[t].max_error);
        EXPECT_EQ(x[t].active, y[t].active);
        EXPECT_EQ(x[t].form.family, y[t].form.family);
        EXPECT_EQ(x[t].form.center, y[t].form.center);
        EXPECT_EQ(x[t].form.half_range, y[t].form.half_range);
        EXPECT_EQ(x[t].form.exponents, y[t].form.exponents);
        EXPECT_EQ(x[t].form.coefficients, y[t].form.coefficients);
    }
}

TEST(SearchUnionTest, TiesAreDeterministic) {
    // "x" and "w" are copies: a line in either explains the union equally well. The first
    // dimension set wins, and the same call gives the same models every time.
    const Dataset data =
        make_data({"x", "w"}, {{0.0, 1.0}, {0.0, 1.0}}, {"y", "z"}, {{0.0, 3.0}, {1.0, -1.0}}, 0.1);
    const auto a = singleton(data, 0), b = singleton(data, 1);
    const UnionOutcome first = merge(data, a, b);
    ASSERT_TRUE(first.mergeable);
    EXPECT_EQ(first.models[0].form.family, (Family{1, {0}}));
    EXPECT_EQ(first.models[1].form.family, (Family{1, {0}}));
    for (int k = 0; k < 3; ++k) {
        const UnionOutcome again = merge(data, a, b);
        ASSERT_TRUE(again.mergeable);
        EXPECT_EQ(again.complexities, first.complexities);
        expect_same_models(again.models, first.models);
    }
}

TEST(SearchUnionTest, NoisyTiesAreDeterministic) {
    std::mt19937 random(77);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    std::vector<double> a_in, b_in, y;
    for (int i = 0; i < 24; ++i) {
        const double a = uniform(random), b = uniform(random);
        a_in.push_back(a);
        b_in.push_back(b);
        y.push_back(1.0 + a - 0.5 * b + 0.05 * uniform(random));
    }
    const Dataset data = make_data({"a", "b"}, {a_in, b_in}, {"y"}, {y}, 0.1);
    const TestSet first_half = fitted_set(data, range(0, 12), {Family{1, {0, 1}}});
    const TestSet second_half = fitted_set(data, range(12, 24), {Family{1, {0, 1}}});
    const UnionOutcome first = merge(data, first_half, second_half);
    ASSERT_TRUE(first.mergeable);
    EXPECT_EQ(first.complexities, (std::vector{UnionComplexity::explained_at(3)}));
    EXPECT_EQ(first.models[0].form.family, (Family{1, {0, 1}}));
    const UnionOutcome again = merge(data, first_half, second_half);
    expect_same_models(again.models, first.models);
}

// ---- Solver faults ----

class FailingProblem final : public ChebyshevProblem {
  public:
    void add_rows(const Eigen::MatrixXd&, const Eigen::VectorXd&, const Eigen::VectorXd&) override {
    }
    Solution solve() override {
        Solution solution;
        solution.failure = "injected failure";
        return solution;
    }
};

class FailingBackend final : public LpBackend {
  public:
    std::unique_ptr<ChebyshevProblem> create(std::size_t) override {
        return std::make_unique<FailingProblem>();
    }
};

TEST(SearchUnionTest, SolverFailuresRefuseAndAreReported) {
    const Dataset data = make_data({"x"}, {{0.0, 1.0}}, {"y"}, {{0.0, 3.0}}, 0.1);
    FitCounters counters;
    const FitContext failing{std::make_shared<FailingBackend>(), false, &counters};
    const UnionOutcome outcome = merge(data, singleton(data, 0), singleton(data, 1), failing);
    EXPECT_FALSE(outcome.mergeable);
    EXPECT_GT(outcome.failed_fits, 0u);
    EXPECT_EQ(outcome.failure, "injected failure");
    EXPECT_EQ(counters.failures.load(), outcome.failed_fits);
}

TEST(SearchUnionTest, NoFitNeededWhenAPartExplainsTheUnion) {
    // Equal outputs: the part's constant already explains the union, so no LP is solved.
    const Dataset data = make_data({"x"}, {{0.0, 1.0}}, {"y"}, {{5.0, 5.0}}, 0.1);
    FitCounters counters;
    const FitContext failing{std::make_shared<FailingBackend>(), false, &counters};
    const UnionOutcome outcome = merge(data, singleton(data, 0), singleton(data, 1), failing);
    EXPECT_TRUE(outcome.mergeable);
    EXPECT_EQ(outcome.failed_fits, 0u);
    EXPECT_EQ(counters.fits.load(), 0u);
}

TEST(RefusalMemoryTest, ARefusalCoversSupersetsAndTheFamiliesItContains) {
    RefusalMemory memory;
    memory.remember(0, Family{3, {1, 2}}, {2, 5, 9});
    EXPECT_TRUE(memory.refuses(0, Family{3, {1, 2}}, {2, 5, 9}));
    EXPECT_TRUE(memory.refuses(0, Family{3, {1, 2}}, {0, 2, 5, 7, 9}));
    EXPECT_TRUE(memory.refuses(0, Family{1, {1, 2}}, {0, 2, 5, 7, 9}));
    EXPECT_TRUE(memory.refuses(0, Family{3, {2}}, {2, 5, 9})) << "a subset of its inputs";
    EXPECT_TRUE(memory.refuses(0, Family{2, {1}}, {0, 2, 5, 9}));
    EXPECT_TRUE(memory.refuses(0, Family{}, {2, 5, 9})) << "the constants are in every family";
    EXPECT_FALSE(memory.refuses(0, Family{4, {1, 2}}, {2, 5, 9})) << "a higher degree may do";
    EXPECT_FALSE(memory.refuses(0, Family{4, {1}}, {2, 5, 9})) << "so may one on fewer inputs";
    EXPECT_FALSE(memory.refuses(0, Family{3, {1, 2}}, {2, 5, 8})) << "point 9 is missing";
    EXPECT_FALSE(memory.refuses(0, Family{2, {1}}, {5, 9})) << "point 2 is missing";
    EXPECT_FALSE(memory.refuses(0, Family{3, {1, 3}}, {2, 5, 9})) << "other inputs";
    EXPECT_FALSE(memory.refuses(0, Family{1, {1, 2, 3}}, {2, 5, 9})) << "more inputs";
    EXPECT_FALSE(memory.refuses(1, Family{3, {1, 2}}, {2, 5, 9})) << "another output";
    // Inputs 1 and 65 share a bit of the quick filter; the lists still tell them apart.
    EXPECT_FALSE(memory.refuses(0, Family{3, {65}}, {2, 5, 9}));
}

TEST(RefusalMemoryTest, EveryRefusalIsKept) {
    // The merge phase tries a large set with one neighbour after another: the refusal found
    // with the first must still answer after many others on the same inputs.
    RefusalMemory memory;
    memory.remember(0, Family{2, {0}}, {1, 2, 3});
    for (PointIndex k = 0; k < 100; ++k) memory.remember(0, Family{2, {0}}, {10 + k, 200 + k});
    EXPECT_TRUE(memory.refuses(0, Family{2, {0}}, {0, 1, 2, 3, 4}));
    EXPECT_TRUE(memory.refuses(0, Family{1, {0}}, {10, 150, 200}));
    EXPECT_FALSE(memory.refuses(0, Family{2, {0}}, {10, 201}));
}

// What the memory refuses, the LP refuses: a refusal found by a fit of degree 3 in two inputs
// on a subset S, and every family it is taken to cover (a lower degree, fewer inputs) on S and
// on a superset of S, solved to the optimum, is above the refusal bound.
TEST(RefusalMemoryTest, AContainedFamilyTheMemoryRefusesCannotExplain) {
    std::vector<double> x0, x1, y;
    for (int i = 0; i < 12; ++i) {
        for (int j = 0; j < 12; ++j) {
            x0.push_back(-1.0 + 2.0 * i / 11.0);
            x1.push_back(-1.0 + 2.0 * j / 11.0);
            y.push_back(std::sin(3.0 * x0.back()) * std::cos(2.5 * x1.back()));
        }
    }
    const Dataset data = make_data({"x0", "x1"}, {x0, x1}, {"y"}, {y}, 0.01);
    std::vector<PointIndex> all(data.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<PointIndex>(i);
    const FitContext context = glpk();
    const Family refused{3, {0, 1}};
    const FitResult decided = fit_family(data, 0, all, refused, {}, FitGoal::decide, context);
    ASSERT_EQ(decided.status, FitResult::Status::cannot_explain);
    ASSERT_GT(decided.max_error, 1.0 + kRejectMargin);
    ASSERT_LT(decided.active.size(), all.size()) << "the refusal is on a subset";
    RefusalMemory memory;
    memory.remember(0, refused, decided.active);

    const FitContext reference{make_glpk_backend(), true, nullptr};
    int covered = 0;
    for (const Family& family : {Family{}, Family{1, {0}}, Family{2, {0}}, Family{3, {0}},
                                 Family{3, {1}}, Family{1, {0, 1}}, Family{2, {0, 1}}, refused}) {
        const std::string name = family.describe(data.input_names);
        ASSERT_TRUE(memory.refuses(0, family, all)) << name;
        ASSERT_TRUE(memory.refuses(0, family, decided.active)) << name;
        const std::vector<PointIndex>* point_sets[] = {&decided.active, &all};
        for (const std::vector<PointIndex>* points : point_sets) {
            const FitResult fit =
                fit_family(data, 0, *points, family, {}, FitGoal::best, reference);
            ASSERT_NE(fit.status, FitResult::Status::failed) << fit.failure;
            EXPECT_GT(fit.max_error, 1.0 + kRejectMargin) << name << " on " << points->size();
        }
        ++covered;
    }
    EXPECT_EQ(covered, 8);
    // A family not contained in the refused one is left to its LP.
    EXPECT_FALSE(memory.refuses(0, Family{4, {0}}, all));
    EXPECT_FALSE(memory.refuses(0, Family{1, {0, 1, 2}}, all));
}

TEST(SearchUnionTest, ARetriedRefusalIsAnsweredFromMemoryAlike) {
    // The step of TwoLevelsOfAStepCannotMerge: the low level refuses the high one's first point,
    // and keeps refusing it once it has grown by points of its own level.
    std::vector<double> x, y;
    for (int i = 0; i < 20; ++i) {
        x.push_back(i);
        y.push_back(i < 10 ? 0.0 : 10.0);
    }
    const Dataset data = make_data({"x"}, {x}, {"y"}, {y}, 0.1);
    const TestSet high = singleton(data, 10);
    const TestSet low = fitted_set(data, range(0, 9), {Family{}});
    const TestSet grown = fitted_set(data, range(0, 10), {Family{}});
    FitCounters counters;
    const FitContext context{make_glpk_backend(), false, &counters};
    RefusalMemory memory;
    const auto search = [&](const TestSet& a, RefusalMemory* refusals) {
        return search_union(data, data.groups[0], a.view(), high.view(),
                            sorted_union(a.points, high.points), context, refusals);
    };
    const UnionOutcome first = search(low, &memory);
    EXPECT_FALSE(first.mergeable);
    const std::uint64_t fits_first = counters.fits.load();
    EXPECT_GT(fits_first, 0u);

    const UnionOutcome without_memory = search(grown, nullptr);
    const std::uint64_t fits_without = counters.fits.load() - fits_first;
    EXPECT_GT(fits_without, 0u);
    const UnionOutcome with_memory = search(grown, &memory);
    EXPECT_EQ(counters.fits.load() - fits_first - fits_without, 0u)
        << "the first refusal's subset is in the grown union: no LP needed";
    EXPECT_EQ(with_memory.mergeable, without_memory.mergeable);
    EXPECT_EQ(with_memory.complexities, without_memory.complexities);
    EXPECT_EQ(with_memory.budgets, without_memory.budgets);

    // A reference run (every LP on all points) is the baseline: it neither reads nor records.
    const FitContext reference{make_glpk_backend(), true, &counters};
    RefusalMemory unused;
    const std::uint64_t before = counters.fits.load();
    search_union(data, data.groups[0], low.view(), high.view(),
                 sorted_union(low.points, high.points), reference, &unused);
    const std::uint64_t reference_fits = counters.fits.load() - before;
    search_union(data, data.groups[0], low.view(), high.view(),
                 sorted_union(low.points, high.points), reference, &unused);
    EXPECT_EQ(counters.fits.load() - before, 2 * reference_fits);
}

TEST(SearchUnionTest, TheFamilyChoiceSkipsAFamilyTheSearchRefused) {
    // y = x1 exactly, x0 unrelated. A = {0, 1} stores a line in x0, B = {2} a constant: the
    // union is a line in x1, and at that level the line in x0 (same complexity, as many
    // inputs) was refused by the search first. Choosing between the two, the memory answers
    // for the line in x0 without its LP, and for the constant (complexity 1, tried first);
    // the chosen model is the same.
    const Dataset data =
        make_data({"x0", "x1"}, {{0.0, 1.0, 2.0}, {0.0, 1.0, 3.0}}, {"y"}, {{0.0, 1.0, 3.0}}, 0.1);
    const TestSet a = fitted_set(data, {0, 1}, {Family{1, {0}}});
    const TestSet b = singleton(data, 2);
    const auto union_points = sorted_union(a.points, b.points);
    FitCounters counters;
    const FitContext context{make_glpk_backend(), false, &counters};
    const UnionOutcome without_memory =
        search_union(data, data.groups[0], a.view(), b.view(), union_points, context, nullptr);
    const std::uint64_t fits_without = counters.fits.load();
    RefusalMemory memory;
    const UnionOutcome with_memory =
        search_union(data, data.groups[0], a.view(), b.view(), union_points, context, &memory);
    const std::uint64_t fits_with = counters.fits.load() - fits_without;

    ASSERT_TRUE(without_memory.mergeable);
    ASSERT_TRUE(with_memory.mergeable);
    EXPECT_EQ(with_memory.models[0].form.family, (Family{1, {1}}));
    EXPECT_EQ(with_memory.complexities, without_memory.complexities);
    EXPECT_EQ(with_memory.models[0].form.family, without_memory.models[0].form.family);
    EXPECT_EQ(with_memory.models[0].form.coefficients, without_memory.models[0].form.coefficients);
    EXPECT_EQ(with_memory.models[0].max_error, without_memory.models[0].max_error);
    EXPECT_EQ(fits_with + 2, fits_without)
        << "the constant and the line in x0 are not fitted again";
}

TEST(UnionComplexity, RecordedValuesAreTheTraceFilesNumbers) {
    EXPECT_EQ(UnionComplexity::explained_at(3).recorded_value(), 3);
    EXPECT_EQ(UnionComplexity::unexplained().recorded_value(), 0);
    EXPECT_EQ(UnionComplexity{}.recorded_value(), -1);
    EXPECT_EQ(UnionComplexity::from_recorded_value(3), UnionComplexity::explained_at(3));
    EXPECT_EQ(UnionComplexity::from_recorded_value(0), UnionComplexity::unexplained());
    EXPECT_EQ(UnionComplexity::from_recorded_value(-1).outcome,
              UnionComplexity::Outcome::not_searched);
}

}  // namespace
}  // namespace cocotte
