// The complexity search for a union: candidate families, binary search, deterministic choice.
#include <cocotte/complexity.hpp>
#include <cocotte/explained.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace cocotte {
namespace {

// Subsets of the parts' dimensions are enumerated in full only up to this many dimensions;
// beyond it, only subsets missing at most one of them (the cost would double per dimension).
constexpr std::size_t kFullSubsetLimit = 6;

// Refusals kept per output and input set: the merge phase retries the pairs refused around one
// growing set, each with its own refusing subset.
constexpr std::size_t kRefusalsPerInputSet = 128;

std::vector<int> sorted_union(const std::vector<int>& a, const std::vector<int>& b) {
    std::vector<int> out;
    std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
    return out;
}

bool varies_on(const Dataset& data, const std::vector<PointIndex>& points, int dim) {
    const double first = data.inputs(points.front(), dim);
    for (PointIndex p : points) {
        if (data.inputs(p, dim) != first) return true;
    }
    return false;
}

bool explains_points(const Form& form, const Dataset& data, std::size_t output,
                     const std::vector<PointIndex>& points, double* worst) {
    double max_error = 0.0;
    std::vector<double> row;
    for (PointIndex p : points) {
        data.input_row(p, row);
        const double error = normalised_error(form.evaluate(row.data()), data.outputs(p, output),
                                              data.precisions(p, output));
        if (!explains(error)) return false;
        max_error = std::max(max_error, error);
    }
    if (worst) *worst = std::max(*worst, max_error);
    return true;
}

// Candidate input sets: subsets of the parts' inputs, alone or with one other input (the
// paper's heuristic), restricted to inputs that vary on the union, ordered by size then
// lexicographically.
std::vector<std::vector<int>> candidate_input_sets(const Dataset& data,
                                                   const std::vector<PointIndex>& points,
                                                   const std::vector<int>& part_inputs) {
    std::vector<int> base;
    for (int dim : part_inputs) {
        if (varies_on(data, points, dim)) base.push_back(dim);
    }
    std::vector<int> extras;
    for (int dim = 0; dim < static_cast<int>(data.input_count()); ++dim) {
        if (!std::binary_search(part_inputs.begin(), part_inputs.end(), dim) &&
            varies_on(data, points, dim)) {
            extras.push_back(dim);
        }
    }
    std::vector<std::vector<int>> subsets;
    const std::size_t b = base.size();
    for (std::size_t mask = 0; mask < (std::size_t{1} << b); ++mask) {
        if (b > kFullSubsetLimit && static_cast<std::size_t>(__builtin_popcountll(mask)) + 1 < b) {
            continue;
        }
        std::vector<int> subset;
        for (std::size_t i = 0; i < b; ++i) {
            if (mask & (std::size_t{1} << i)) subset.push_back(base[i]);
        }
        subsets.push_back(subset);
    }
    std::vector<std::vector<int>> candidates = subsets;
    for (const auto& subset : subsets) {
        for (int extra : extras) {
            auto with_extra = subset;
            with_extra.insert(std::upper_bound(with_extra.begin(), with_extra.end(), extra), extra);
            candidates.push_back(std::move(with_extra));
        }
    }
    std::sort(candidates.begin(), candidates.end(), [](const auto& x, const auto& y) {
        if (x.size() != y.size()) return x.size() < y.size();
        return x < y;
    });
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    return candidates;
}

// The largest degree a dimension set affords within `level`, or -1 if none.
int degree_for_level(const std::vector<int>& inputs, int level) {
    if (inputs.empty()) return level >= 1 ? 0 : -1;
    const int degree = (level - 1) / static_cast<int>(inputs.size());
    return degree >= 1 ? degree : -1;
}

// The search on one output dimension of the union.
class DimensionSearch {
  public:
    DimensionSearch(const Dataset& data, std::size_t output, const std::vector<PointIndex>& points,
                    const std::vector<PointIndex>& seed, std::vector<std::vector<int>> candidates,
                    const FitContext& context, RefusalMemory* refusals, UnionOutcome& outcome)
        : data_(data),
          output_(output),
          points_(points),
          seed_(seed),
          candidates_(std::move(candidates)),
          context_(context),
          refusals_(context.reference ? nullptr : refusals),
          outcome_(outcome) {}

    // Does some candidate family within `level` explain the union?
    bool feasible(int level) {
        for (const auto& inputs : candidates_) {
            const int degree = degree_for_level(inputs, level);
            if (degree < 0) continue;
            if (decide(inputs, degree)) return true;
        }
        return false;
    }

    // Among the families within `level` that explain the union: the least complexity (it can
    // be below the search's lower bound when a part's own complexity was not minimal), then the
    // fewest dimensions, then the least max error (optimum fits), then the first dimension set.
    std::optional<DimensionModel> choose(int level) {
        struct Option {
            int complexity;
            std::size_t index;  // into candidates_, which are sorted by size then inputs
        };
        std::vector<Option> options;
        for (std::size_t i = 0; i < candidates_.size(); ++i) {
            const int degree = degree_for_level(candidates_[i], level);
            if (degree >= 0) options.push_back({Family{degree, candidates_[i]}.complexity(), i});
        }
        std::stable_sort(options.begin(), options.end(), [&](const Option& x, const Option& y) {
            if (x.complexity != y.complexity) return x.complexity < y.complexity;
            return candidates_[x.index].size() < candidates_[y.index].size();
        });
        std::optional<DimensionModel> best;
        std::pair<int, std::size_t> best_key;
        for (const Option& option : options) {
            const auto& inputs = candidates_[option.index];
            const std::pair<int, std::size_t> key{option.complexity, inputs.size()};
            if (best && key != best_key) break;
            const Family family{degree_for_level(inputs, level), inputs};
            // A proved refusal cannot explain: no LP for it (the LP would refuse again).
            if (refusals_ && refusals_->refuses(output_, family, points_)) continue;
            const FitResult fit = run(family, FitGoal::optimum);
            remember_refusal(family, fit);
            if (fit.status != FitResult::Status::explains) continue;
            if (!best || fit.max_error < best->max_error - kErrorTieTolerance) {
                best = DimensionModel{fit.form, option.complexity, fit.max_error, fit.active};
                best_key = key;
            }
        }
        return best;
    }

  private:
    bool decide(const std::vector<int>& inputs, int degree) {
        auto& known = known_[inputs];
        // Monotone in the degree for a fixed dimension set.
        if (known.least_explaining >= 0 && degree >= known.least_explaining) return true;
        if (degree <= known.most_failing) return false;
        const Family family{degree, inputs};
        if (refusals_ && refusals_->refuses(output_, family, points_)) {
            known.most_failing = std::max(known.most_failing, degree);
            return false;
        }
        const FitResult fit =
            run(family, FitGoal::decide, decide_seed_.empty() ? seed_ : decide_seed_);
        if (fit.status == FitResult::Status::explains) {
            known.least_explaining =
                known.least_explaining < 0 ? degree : std::min(known.least_explaining, degree);
            return true;
        }
        remember_refusal(family, fit);
        if (fit.status == FitResult::Status::cannot_explain &&
            fit.max_error > 1.0 + kRejectMargin) {
            // The points that refused this family are likely to refuse the next one on the
            // union too (a sibling set differing by one input, the same inputs at another
            // degree): the next decisions start from them. Only the path of a decision changes,
            // not its answer; the fits that make a set's model keep the parts' seeds.
            decide_seed_ = seed_;
            decide_seed_.insert(decide_seed_.end(), fit.refusing_core.begin(),
                                fit.refusing_core.end());
        }
        known.most_failing = std::max(known.most_failing, degree);
        return false;
    }

    // Above the margin only when the LP refused on its subset (`active`): a fit that ends on
    // all points without explaining them is within 1 + kRejectMargin, proves nothing about
    // its binding points alone, and is not remembered.
    void remember_refusal(const Family& family, const FitResult& fit) {
        if (refusals_ && fit.status == FitResult::Status::cannot_explain &&
            fit.max_error > 1.0 + kRejectMargin) {
            refusals_->remember(output_, family, fit.active);
        }
    }

    FitResult run(const Family& family, FitGoal goal) { return run(family, goal, seed_); }
    FitResult run(const Family& family, FitGoal goal, const std::vector<PointIndex>& seed) {
        FitResult fit = fit_family(data_, output_, points_, family, seed, goal, context_);
        if (fit.status == FitResult::Status::failed) {
            if (outcome_.failed_fits++ == 0) outcome_.failure = fit.failure;
        }
        return fit;
    }

    struct Known {
        int least_explaining = -1;
        int most_failing = -1;
    };
    const Dataset& data_;
    std::size_t output_;
    const std::vector<PointIndex>& points_;
    std::vector<PointIndex> seed_;
    std::vector<PointIndex> decide_seed_;  // seed_ and the last refusing subset, once one refused
    std::vector<std::vector<int>> candidates_;
    const FitContext& context_;
    RefusalMemory* refusals_;  // may be null
    UnionOutcome& outcome_;
    std::map<std::vector<int>, Known> known_;
};

struct PendingDimension {
    std::size_t index;  // position in the group
    int low;            // no search below: comp(A u B) >= max(comp A, comp B) for true minima
    int high;           // known feasible
    std::unique_ptr<DimensionSearch> search;
};

}  // namespace

namespace {

std::uint64_t input_bits_of(const Family& family) {
    std::uint64_t bits = 0;
    for (int input : family.inputs) bits |= std::uint64_t{1} << (static_cast<unsigned>(input) % 64);
    return bits;
}

// `subset` within `points`, both sorted; a point missing ends the search, which on a union that
// does not hold the subset is most often within its first few points.
bool contains_all(const std::vector<PointIndex>& points, const std::vector<PointIndex>& subset) {
    if (subset.empty()) return true;
    if (points.empty() || subset.front() < points.front() || subset.back() > points.back())
        return false;
    auto from = points.begin();
    for (PointIndex p : subset) {
        from = std::lower_bound(from, points.end(), p);
        if (from == points.end() || *from != p) return false;
    }
    return true;
}

}  // namespace

bool RefusalMemory::refuses(std::size_t output, const Family& family,
                            const std::vector<PointIndex>& points) const {
    const std::lock_guard lock(mutex_);
    const auto found = refusals_.find(output);
    if (found == refusals_.end()) return false;
    const std::uint64_t bits = family.is_constant() ? 0 : input_bits_of(family);
    // The most recent first: a retried pair's refusal is among the last ones found.
    const auto& kept = found->second;
    for (auto it = kept.rbegin(); it != kept.rend(); ++it) {
        const Refusal& refusal = *it;
        if ((bits & ~refusal.input_bits) != 0 || !family.contained_in(refusal.family)) continue;
        if (contains_all(points, refusal.subset)) return true;
    }
    return false;
}

void RefusalMemory::remember(std::size_t output, const Family& family,
                             std::vector<PointIndex> subset) {
    const std::lock_guard lock(mutex_);
    auto& kept = refusals_[output];
    // At most kRefusalsPerInputSet per input set, the oldest dropped: every lookup scans the
    // output's list, and COCOTTE+ refuses some 100 000 fits at 2 400 arm rows (unbounded, its
    // learning took twice as long).
    std::size_t same_inputs = 0;
    auto oldest = kept.end();
    for (auto it = kept.begin(); it != kept.end(); ++it) {
        if (it->family.inputs != family.inputs) continue;
        if (same_inputs++ == 0) oldest = it;
    }
    if (same_inputs >= kRefusalsPerInputSet) kept.erase(oldest);
    kept.push_back(Refusal{family, input_bits_of(family), std::move(subset)});
}

std::vector<DimensionModel> singleton_models(const Dataset& data, const OutputGroup& group,
                                             PointIndex p) {
    std::vector<DimensionModel> models;
    for (std::size_t output : group.outputs) {
        models.push_back(DimensionModel{Form::constant(data.outputs(p, output)), 1, 0.0, {p}});
    }
    return models;
}

UnionOutcome search_union(const Dataset& data, const OutputGroup& group, const SetView& a,
                          const SetView& b, const std::vector<PointIndex>& union_points,
                          const FitContext& context, RefusalMemory* refusals) {
    std::vector<int> budgets(group.outputs.size());
    for (std::size_t t = 0; t < budgets.size(); ++t) {
        budgets[t] = (*a.models)[t].complexity + (*b.models)[t].complexity;
    }
    return search_fit(data, group, {a, b}, union_points, budgets, nullptr, context,
                      std::numeric_limits<int>::max(), refusals);
}

UnionOutcome search_fit(const Dataset& data, const OutputGroup& group,
                        const std::vector<SetView>& parts,
                        const std::vector<PointIndex>& union_points,
                        const std::vector<int>& budgets,
                        const std::vector<DimensionModel>* input_hints, const FitContext& context,
                        int level_cap, RefusalMemory* refusals) {
    UnionOutcome outcome;
    const std::size_t output_count = group.outputs.size();
    outcome.models.resize(output_count);
    outcome.kept_part_function.assign(output_count, false);
    outcome.complexities.assign(output_count, UnionComplexity{});
    outcome.budgets = budgets;
    std::vector<PendingDimension> pending;

    // First pass, cheap to expensive: a part's own function may explain the whole union; else
    // the union must be explainable within the budget at all, or the merge is refused at once.
    for (std::size_t t = 0; t < output_count; ++t) {
        const std::size_t output = group.outputs[t];
        const int budget = outcome.budgets[t];
        int low = 0;
        for (const SetView& part : parts) low = std::max(low, (*part.models)[t].complexity);

        // The simpler part first; on equal complexity, the earlier one.
        std::vector<std::size_t> order(parts.size());
        for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
        std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
            return (*parts[x].models)[t].complexity < (*parts[y].models)[t].complexity;
        });
        int high = budget;
        std::optional<DimensionModel> part_model;
        for (std::size_t k = 0; k < order.size() && !part_model; ++k) {
            if ((*parts[order[k]].models)[t].complexity > budget) continue;
            const DimensionModel& candidate = parts[order[k]].model(t);
            double worst = candidate.max_error;
            bool explained = true;
            for (std::size_t other = 0; other < parts.size() && explained; ++other) {
                if (other == order[k]) continue;
                explained =
                    explains_points(candidate.form, data, output, *parts[other].points, &worst);
            }
            if (explained) {
                part_model = candidate;
                part_model->max_error = worst;
            }
        }
        if (part_model && part_model->complexity <= low) {
            // No family can do better than the largest part's complexity: the part's function
            // decides the union without an LP (an accepted one then stores its family's
            // Chebyshev fit).
            outcome.complexities[t] = UnionComplexity::explained_at(part_model->complexity);
            outcome.models[t] = std::move(*part_model);
            outcome.kept_part_function[t] = true;
            continue;
        }
        std::vector<PointIndex> seed;
        std::vector<int> part_inputs;
        for (const SetView& part : parts) {
            const DimensionModel& model = part.model(t);
            seed.insert(seed.end(), model.active.begin(), model.active.end());
            part_inputs = sorted_union(part_inputs, model.form.family.inputs);
        }
        if (input_hints)
            part_inputs = sorted_union(part_inputs, (*input_hints)[t].form.family.inputs);
        auto search = std::make_unique<DimensionSearch>(
            data, output, union_points, seed, candidate_input_sets(data, union_points, part_inputs),
            context, refusals, outcome);
        // Past the cap (never below the search's lower bound) the answer is "too complex"
        // without a search; at or under it, the search below gives what an uncapped one would.
        const int cap = std::min(budget, std::max(level_cap, low));
        if (part_model && part_model->complexity <= cap) {
            high = part_model->complexity;
        } else if (!search->feasible(cap)) {
            outcome.complexities[t] = UnionComplexity::unexplained();
            return outcome;  // refused: some dimension cannot stay within its budget
        } else {
            high = cap;
        }
        // A budget below a part's complexity (a remainder's) leaves nothing to search below it.
        pending.push_back(PendingDimension{t, std::min(low, high), high, std::move(search)});
    }

    for (auto& dimension : pending) {
        int low = dimension.low;
        int high = dimension.high;
        while (low < high) {
            const int middle = low + (high - low) / 2;
            if (dimension.search->feasible(middle)) {
                high = middle;
            } else {
                low = middle + 1;
            }
        }
        auto chosen = dimension.search->choose(high);
        if (!chosen) {
            // Only a solver failure can make a feasible level yield nothing.
            outcome.complexities[dimension.index] = UnionComplexity::unexplained();
            return outcome;
        }
        outcome.complexities[dimension.index] = UnionComplexity::explained_at(chosen->complexity);
        outcome.models[dimension.index] = std::move(*chosen);
    }
    outcome.mergeable = true;
    return outcome;
}

DimensionModel chebyshev_model(const Dataset& data, std::size_t output,
                               const std::vector<PointIndex>& points, const DimensionModel& model,
                               const FitContext& context, std::size_t& failed_fits) {
    // `best`, not `optimum`: an optimum that rounds a hair above 1 must still come back, to be
    // compared with the kept function rather than lost.
    const FitResult fit =
        fit_family(data, output, points, model.form.family, model.active, FitGoal::best, context);
    if (fit.status == FitResult::Status::failed) {
        ++failed_fits;
        return model;
    }
    if (fit.max_error > model.max_error) return model;
    return DimensionModel{fit.form, model.complexity, fit.max_error, fit.active};
}

void store_chebyshev_models(const Dataset& data, const OutputGroup& group,
                            const std::vector<PointIndex>& points,
                            std::vector<DimensionModel>& models, const std::vector<bool>& kept,
                            const FitContext& context, std::size_t& failed_fits) {
    for (std::size_t t = 0; t < models.size(); ++t) {
        if (kept[t]) {
            models[t] =
                chebyshev_model(data, group.outputs[t], points, models[t], context, failed_fits);
        }
    }
}

}  // namespace cocotte
