// Small datasets and fitted sets for the tests written from the rules (test_rule_*.cpp).
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <cocotte/complexity.hpp>
#include <cocotte/fit.hpp>
#include <cocotte/partition.hpp>

namespace cocotte::rules {

// Columns given as vectors (inputs, then outputs), one precision for every output value and
// one output group holding every output.
inline Dataset columns(const std::vector<std::vector<double>>& inputs,
                       const std::vector<std::vector<double>>& outputs, double precision) {
    Dataset data;
    // Names appended rather than concatenated: GCC 12 warns falsely on "x" + std::to_string.
    for (std::size_t c = 0; c < inputs.size(); ++c) {
        data.input_names.emplace_back("x").append(std::to_string(c));
    }
    OutputGroup group;
    for (std::size_t c = 0; c < outputs.size(); ++c) {
        data.output_names.emplace_back("y").append(std::to_string(c));
        group.outputs.push_back(c);
    }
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

inline FitContext glpk(FitCounters* counters = nullptr) {
    return FitContext{make_glpk_backend(), false, counters};
}

inline FitResult optimum(const Dataset& data, const std::vector<PointIndex>& points,
                         const Family& family, std::size_t output = 0) {
    return fit_family(data, output, points, family, {}, FitGoal::optimum, glpk());
}

inline FitResult decide(const Dataset& data, const std::vector<PointIndex>& points,
                        const Family& family, std::size_t output = 0) {
    return fit_family(data, output, points, family, {}, FitGoal::decide, glpk());
}

inline bool explains(const Dataset& data, const std::vector<PointIndex>& points,
                     const Family& family, std::size_t output = 0) {
    return decide(data, points, family, output).status == FitResult::Status::explains;
}

// The optimum fit of `family` on `points` as a set's model (the family must explain them).
inline DimensionModel fitted_model(const Dataset& data, const std::vector<PointIndex>& points,
                                   const Family& family, std::size_t output = 0) {
    const FitResult fit = optimum(data, points, family, output);
    EXPECT_EQ(fit.status, FitResult::Status::explains) << family.describe(data.input_names);
    return DimensionModel{fit.form, family.complexity(), fit.max_error, fit.active};
}

// A set owning what its SetView points to.
struct TestSet {
    std::vector<PointIndex> points;
    std::vector<DimensionModel> models;
    SetView view() const { return SetView{&points, &models}; }
};

inline TestSet fitted_set(const Dataset& data, std::vector<PointIndex> points,
                          const std::vector<Family>& families) {
    TestSet set{std::move(points), {}};
    for (std::size_t t = 0; t < families.size(); ++t) {
        set.models.push_back(fitted_model(data, set.points, families[t], t));
    }
    return set;
}

inline UnionOutcome merge(const Dataset& data, const TestSet& a, const TestSet& b,
                          const FitContext& context = glpk()) {
    return search_union(data, data.groups[0], a.view(), b.view(), sorted_union(a.points, b.points),
                        context);
}

// A union's complexity per output as the trace file records it: the complexity when explained,
// 0 when nothing within the budget explains it, -1 when an earlier output had refused.
inline std::vector<int> recorded(const UnionOutcome& outcome) {
    std::vector<int> values;
    for (const UnionComplexity& c : outcome.complexities) values.push_back(c.recorded_value());
    return values;
}

inline std::vector<PointIndex> range(PointIndex from, PointIndex to) {
    std::vector<PointIndex> out;
    for (PointIndex p = from; p < to; ++p) out.push_back(p);
    return out;
}

}  // namespace cocotte::rules
