// COCOTTE+, point stealing (../shared/docs/VARIANTS.md, section A), with that page's fixes:
// a leaf costs n_out (D.1), the pair key is a strict weak order (D.4), stable ids and a cache
// keyed by them instead of addresses (D.2), and costs compared as totals (D.6, as the authors).
#include <algorithm>
#include <limits>
#include <memory>
#include <numeric>
#include <unordered_map>

#include <cocotte/phase.hpp>
#include <cocotte/plus_remainder.hpp>

namespace cocotte {

int PlusNode::cost() const {
    int total = 0;
    for (const DimensionModel& model : models) total += model.complexity;
    return total;
}

PlusForest::PlusForest(const Dataset& data, const OutputGroup& group, std::size_t points) {
    const auto n = static_cast<PointIndex>(data.size());
    nodes_.reserve(2 * static_cast<std::size_t>(n));
    for (PointIndex p = 0; p < n; ++p) {
        nodes_.push_back(PlusNode{p, {}, {p}, singleton_models(data, group, p)});
        root_of_point_.push_back(p);
    }
    parent_.assign(n, kNoParent);
    alive_.assign(n, 1);
    add_points(points);
}

void PlusForest::add_points(std::size_t points) {
    for (auto p = static_cast<PointIndex>(added_points_); p < points; ++p) roots_.push_back(p);
    added_points_ = std::max(added_points_, points);
}

std::vector<SetId> PlusForest::branch(PointIndex p) const {
    std::vector<SetId> path{p};
    while (parent_[path.back()] != kNoParent) path.push_back(parent_[path.back()]);
    return path;
}

int PlusForest::total_cost() const {
    int total = 0;
    for (SetId root : roots_) total += nodes_[root].cost();
    return total;
}

SetId PlusForest::add_node(std::vector<SetId> children, std::vector<DimensionModel> models) {
    std::sort(children.begin(), children.end());
    const SetId id = next_id();
    PlusNode node{id, std::move(children), {}, std::move(models)};
    for (SetId child : node.children) {
        node.points = sorted_union(node.points, nodes_.at(child).points);
        parent_.at(child) = id;
    }
    nodes_.push_back(std::move(node));
    parent_.push_back(kNoParent);
    alive_.push_back(1);
    return id;
}

void PlusForest::replace_roots(const std::vector<SetId>& removed, const std::vector<SetId>& added,
                               const std::vector<SetId>& discarded) {
    std::erase_if(roots_, [&](SetId root) {
        return std::find(removed.begin(), removed.end(), root) != removed.end();
    });
    for (SetId id : discarded) alive_.at(id) = 0;
    for (SetId id : added) {
        parent_.at(id) = kNoParent;
        roots_.push_back(id);
        for (PointIndex p : nodes_[id].points) root_of_point_[p] = id;
    }
}

Partition PlusForest::partition() const {
    Partition sets;
    for (SetId root : roots_) {
        const PlusNode& node = nodes_[root];
        sets.emplace(root, PointSet{root, node.points, node.models});
    }
    return sets;
}

namespace {

// Q (VARIANTS.md A.3.1): every unordered pair of points once, in ascending key (distance,
// smaller point, larger point) -- a strict weak order (D.4). The distance is the point metric
// COCOTTE's own pairs use (PointDistance with LearnOptions::distance: by default L1 over the
// inputs and the group's outputs on raw values, the authors' COCOTTE+ distance), in double
// precision.
// Not held as the M(M-1)/2 pairs: each point p keeps a stream of its partners q > p, of which
// only the next kChunk are in memory, selected by one scan over the partners (nth_element), and
// refilled by another scan after the last key once used up; a heap holds each stream's head.
// Memory O(M kChunk); time O(M^2 log M) for the pops and about M^3 / (3 kChunk) distances for the
// scans (2 400 points: 3.6e7 distances instead of 2.9e6 pairs held at once).
class PairQueue {
  public:
    struct Pair {
        double distance;
        PointIndex p;  // p < q
        PointIndex q;
        bool operator<(const Pair& other) const {
            if (distance != other.distance) return distance < other.distance;
            if (p != other.p) return p < other.p;
            return q < other.q;
        }
    };

    // The pairs among the first `points` points.
    PairQueue(const PointDistance& distance, std::size_t points)
        : distance_(distance), streams_(points) {
        for (PointIndex p = 0; p < streams_.size(); ++p) {
            refill(p, std::nullopt);
            push_head(p);
        }
    }

    std::optional<Pair> pop() {
        if (heap_.empty()) return std::nullopt;
        std::pop_heap(heap_.begin(), heap_.end(), after);
        const Pair top = heap_.back();
        heap_.pop_back();
        Stream& stream = streams_[top.p];
        if (++stream.next == stream.pending.size()) refill(top.p, top);
        push_head(top.p);
        return top;
    }

  private:
    static constexpr std::size_t kChunk = 128;
    struct Stream {
        std::vector<Pair> pending;  // in key order
        std::size_t next = 0;
    };

    static bool after(const Pair& a, const Pair& b) { return b < a; }

    void push_head(PointIndex p) {
        const Stream& stream = streams_[p];
        if (stream.next == stream.pending.size()) return;
        heap_.push_back(stream.pending[stream.next]);
        std::push_heap(heap_.begin(), heap_.end(), after);
    }

    // The next kChunk partners of p after `last` (all of them from the start when empty).
    void refill(PointIndex p, const std::optional<Pair>& last) {
        Stream& stream = streams_[p];
        stream.pending.clear();
        stream.next = 0;
        const auto n = static_cast<PointIndex>(streams_.size());
        for (PointIndex q = p + 1; q < n; ++q) {
            const Pair pair{distance_(p, q), p, q};
            if (!last || *last < pair) stream.pending.push_back(pair);
        }
        if (stream.pending.size() > kChunk) {
            std::nth_element(stream.pending.begin(), stream.pending.begin() + kChunk,
                             stream.pending.end());
            stream.pending.resize(kChunk);
        }
        std::sort(stream.pending.begin(), stream.pending.end());
        stream.pending.shrink_to_fit();
    }

    const PointDistance& distance_;
    std::vector<Stream> streams_;
    std::vector<Pair> heap_;
};

int cost_of(const std::vector<DimensionModel>& models) {
    int total = 0;
    for (const DimensionModel& model : models) total += model.complexity;
    return total;
}

class PlusRun {
  public:
    PlusRun(PhaseContext& context, PlusForest& forest) : context_(context), forest_(forest) {}

    // Passes until one changes nothing, when asked; a pass the step limit cut short is the last.
    // The observer hears each pass start (with what the previous one changed, the reason for
    // this one) and the last one end, unless the step limit cut it short.
    void run(PlusPasses passes) {
        PlusPass event;
        event.group = context_.group_index;
        for (std::size_t pass = 1;; ++pass) {
            if (context_.out_of_steps()) return;
            event.kind = PlusPass::Kind::started;
            event.pass = pass;
            if (context_.observer) context_.observer->plus_pass(event);
            const std::uint64_t merges_before = context_.stats.merges_accepted;
            const std::uint64_t steals_before = context_.stats.steals_accepted;
            ++context_.stats.plus_passes;
            run_pass();
            if (context_.out_of_steps()) return;
            event.merges = static_cast<std::size_t>(context_.stats.merges_accepted - merges_before);
            event.steals = static_cast<std::size_t>(context_.stats.steals_accepted - steals_before);
            const bool stable = event.merges == 0 && event.steals == 0;
            if (passes == PlusPasses::once || stable) {
                event.kind = PlusPass::Kind::ended;
                event.end =
                    passes == PlusPasses::once ? PlusPass::End::once : PlusPass::End::stable;
                if (context_.observer) context_.observer->plus_pass(event);
                return;
            }
        }
    }

  private:
    void run_pass() {
        PairQueue queue(context_.distance, forest_.point_count());
        const std::size_t n = forest_.point_count();
        const double pairs = std::max(1.0, static_cast<double>(n) * static_cast<double>(n - 1) / 2);
        std::uint64_t popped = 0;
        while (!context_.out_of_steps()) {
            const auto pair = queue.pop();
            if (!pair) break;
            ++context_.stats.pairs_popped;
            ++popped;  // this batch's (the stats count every batch's)
            if (forest_.root_of(pair->p) == forest_.root_of(pair->q)) {
                ++context_.stats.pairs_skipped;
                continue;
            }
            ++context_.steps_taken;
            evaluate(*pair);
            if (context_.observer && popped % 1024 == 0) {
                context_.observer->progress("stealing", static_cast<double>(popped) / pairs);
            }
        }
    }

    using Outcome = std::shared_ptr<const UnionOutcome>;
    using Key = std::uint64_t;
    static Key key(SetId a, SetId b) { return (static_cast<Key>(a) << 32) | b; }

    struct Steal {
        SetId victim = 0;
        SetId stolen = 0;
        SetId thief = 0;
        Outcome fit;
        std::shared_ptr<const PlusRemainder> remainder;
    };

    // fit(A, B) with budgets comp_j(A) + comp_j(B) (A.1): search_union's search, remembered by
    // the two node ids (nodes never change, so the answer cannot either). A thief's fit only
    // matters when cheap enough to win, so it is capped (search_fit's `level_cap`): a fit found
    // under a cap is the uncapped one, a refusal under a cap holds for any lower cap.
    Outcome union_fit(SetId a, SetId b, int level_cap = std::numeric_limits<int>::max()) {
        const Key k = key(a, b);
        const auto found = fits_.find(k);
        if (found != fits_.end() &&
            (found->second.outcome->mergeable || level_cap <= found->second.level_cap)) {
            return found->second.outcome;
        }
        const PlusNode& na = forest_.node(a);
        const PlusNode& nb = forest_.node(b);
        std::vector<int> budgets;
        for (std::size_t t = 0; t < na.models.size(); ++t) {
            budgets.push_back(na.models[t].complexity + nb.models[t].complexity);
        }
        auto outcome = std::make_shared<const UnionOutcome>(
            search_fit(context_.data, context_.group, {na.view(), nb.view()},
                       sorted_union(na.points, nb.points), budgets, nullptr, context_.fit,
                       level_cap, context_.refusals));
        fits_[k] = CachedFit{outcome, level_cap};
        return outcome;
    }

    // T minus S (A.4), remembered by (T, S).
    std::shared_ptr<const PlusRemainder> remainder(SetId victim, SetId stolen) {
        const Key k = key(victim, stolen);
        if (const auto found = remainders_.find(k); found != remainders_.end()) {
            return found->second;
        }
        auto rest = std::make_shared<const PlusRemainder>(
            plus_remainder(context_.data, context_.group, forest_, victim, stolen, context_.fit,
                           context_.refusals));
        if (rest->kind != PlusChange::Remainder::orphan) ++context_.stats.remainder_refits;
        if (rest->kind == PlusChange::Remainder::fallback) ++context_.stats.remainder_fallbacks;
        remainders_.emplace(k, rest);
        return rest;
    }

    // plus_remainder_costs_the_tree, remembered by (T, S).
    bool remainder_costs_the_tree(SetId victim, SetId stolen) {
        const Key k = key(victim, stolen);
        if (const auto found = costs_the_tree_.find(k); found != costs_the_tree_.end()) {
            return found->second;
        }
        const bool proved =
            plus_remainder_costs_the_tree(context_.data, context_.group, forest_, victim, stolen,
                                          context_.fit, context_.refusals);
        if (proved) ++context_.stats.remainder_bounds;
        costs_the_tree_.emplace(k, proved);
        return proved;
    }

    // R's cost when it needs no fit: remembered, proved to be cost(T), or a lone orphan (S's
    // parent is the victim and has two children).
    std::optional<int> known_remainder_cost(SetId victim, SetId stolen) {
        if (const auto found = remainders_.find(key(victim, stolen)); found != remainders_.end()) {
            return found->second->cost;
        }
        if (const auto found = costs_the_tree_.find(key(victim, stolen));
            found != costs_the_tree_.end() && found->second) {
            return forest_.node(victim).cost();
        }
        if (forest_.parent(stolen) == victim && forest_.node(victim).children.size() == 2) {
            return remainder(victim, stolen)->cost;
        }
        return std::nullopt;
    }

    void report(const StealTry& tried) {
        if (context_.observer) context_.observer->steal_tried(tried);
    }

    // A.3.3 b/c: S on p's branch, from leaf(p) up to the child of the victim.
    void try_steals(PointIndex p, SetId victim, SetId thief, int& best,
                    std::optional<Steal>& choice) {
        const int n_out = static_cast<int>(context_.group.outputs.size());
        if (walked_.size() < forest_.next_id()) walked_.resize(forest_.next_id());
        walk_.clear();
        for (SetId stolen = p; forest_.parent(stolen) != PlusForest::kNoParent;
             stolen = forest_.parent(stolen)) {
            // V and R cost at least n_out each: once `best` is that low, no steal can be
            // strictly cheaper, and none needs a fit.
            if (best <= 2 * n_out) return;
            // Walked up from here to the victim before, for the same thief, at a best at least
            // this one, and nothing was cheaper: at a lower best nothing can be (a capped fit
            // refused under a cap refuses under a lower one), and every fit it needed is
            // remembered, so stopping here changes no result and skips no LP.
            const Walked& seen = walked_[stolen];
            if (seen.victim == victim && seen.thief == thief && seen.best >= best) break;
            walk_.push_back(stolen);
            ++context_.stats.steals_tried;
            StealTry tried{context_.group_index,     victim, stolen, thief,
                           StealTry::Verdict::bound, best};
            // cost(V) + cost(R) < best with every output of V at least 1 bounds each output of V
            // by best - cost(R) - (n_out - 1). R costs at least n_out; its exact cost is used
            // when known without a fit (remembered, proved, or a lone orphan): a tighter cap only
            // answers "too complex" sooner for fits that could not win.
            const std::optional<int> rest_cost = known_remainder_cost(victim, stolen);
            const int rest_floor = rest_cost.value_or(n_out);
            tried.remainder_cost = rest_cost.value_or(-1);
            if (rest_floor + n_out >= best) {
                report(tried);
                continue;
            }
            Outcome fit = union_fit(thief, stolen, best - rest_floor - (n_out - 1));
            if (!fit->mergeable) {
                tried.verdict = StealTry::Verdict::thief_refused;
                report(tried);
                continue;
            }
            const int fit_cost = cost_of(fit->models);
            tried.thief_cost = fit_cost;
            tried.verdict = StealTry::Verdict::not_cheaper;
            // R costs at least n_out: the steal cannot be strictly cheaper, no refit needed.
            if (fit_cost + n_out >= best) {
                report(tried);
                continue;
            }
            // R costs at most cost(T): a steal that needs it cheaper than that, where it is
            // proved not to be, loses without the refit.
            if (fit_cost + forest_.node(victim).cost() >= best &&
                !remainders_.contains(key(victim, stolen)) &&
                remainder_costs_the_tree(victim, stolen)) {
                tried.remainder_cost = forest_.node(victim).cost();
                report(tried);
                continue;
            }
            auto rest = remainder(victim, stolen);
            const int cost = fit_cost + rest->cost;
            tried.remainder_cost = rest->cost;
            tried.remainder = rest->kind;
            if (cost < best) tried.verdict = StealTry::Verdict::cheaper;
            report(tried);
            if (cost < best) {
                best = cost;
                choice = Steal{victim, stolen, thief, std::move(fit), std::move(rest)};
            }
        }
        // A choice changes both models (their ids leave L for good); without one, the nodes
        // walked are known up to the victim at this best.
        if (choice) return;
        for (SetId stolen : walk_) walked_[stolen] = Walked{victim, thief, best};
    }

    void evaluate(const PairQueue::Pair& pair) {
        const SetId tp = forest_.root_of(pair.p);
        const SetId tq = forest_.root_of(pair.q);
        const int before = forest_.node(tp).cost() + forest_.node(tq).cost();
        ++context_.stats.merges_tried;
        int best = before;
        Outcome merge = union_fit(tp, tq);
        if (merge->mergeable) best = cost_of(merge->models);
        std::optional<Steal> steal;
        const std::uint64_t steals_before = context_.stats.steals_tried;
        try_steals(pair.p, tp, tq, best, steal);
        try_steals(pair.q, tq, tp, best, steal);

        PlusChange change;
        change.group = context_.group_index;
        change.p = pair.p;
        change.q = pair.q;
        change.distance = pair.distance;
        change.removed = {tp, tq};
        change.steals_tried = static_cast<std::size_t>(context_.stats.steals_tried - steals_before);
        if (!steal && !merge->mergeable) {
            if (context_.observer) context_.observer->plus_refused(change);
            return;
        }
        change.cost_before = forest_.total_cost();
        change.roots_before = forest_.roots().size();
        std::vector<SetId> discarded;
        if (!steal) {
            change.kind = PlusChange::Kind::merge;
            change.added = {build(std::vector<SetId>{tp, tq}, *merge)};
            ++context_.stats.merges_accepted;
        } else {
            change.kind = PlusChange::Kind::steal;
            change.victim = steal->victim;
            change.stolen = steal->stolen;
            change.thief = steal->thief;
            change.remainder = steal->remainder->kind;
            // The nodes from S's parent up to the victim leave every tree (read before the new
            // nodes re-parent S and the orphans).
            for (SetId node = forest_.parent(steal->stolen); node != PlusForest::kNoParent;
                 node = forest_.parent(node)) {
                discarded.push_back(node);
                if (node == steal->victim) break;
            }
            change.added.push_back(
                build(std::vector<SetId>{steal->thief, steal->stolen}, *steal->fit));
            const PlusRemainder& rest = *steal->remainder;
            if (rest.kind == PlusChange::Remainder::orphan) {
                change.added.push_back(rest.orphans.front());
            } else {
                std::vector<DimensionModel> models = rest.models;
                store(rest.points, models, rest.kept_part_function);
                change.added.push_back(forest_.add_node(rest.orphans, std::move(models)));
            }
            ++context_.stats.steals_accepted;
        }
        forest_.replace_roots(change.removed, change.added, discarded);
        change.cost_after = forest_.total_cost();
        change.roots_after = forest_.roots().size();
        if (context_.observer) {
            change.forest = &forest_;
            context_.observer->plus_changed(change);
        }
    }

    // The accepted node stores the Chebyshev fit of each chosen family, as COCOTTE's sets do.
    void store(const std::vector<PointIndex>& points, std::vector<DimensionModel>& models,
               const std::vector<bool>& kept) {
        std::size_t failed = 0;
        store_chebyshev_models(context_.data, context_.group, points, models, kept, context_.fit,
                               failed);
    }

    SetId build(std::vector<SetId> children, const UnionOutcome& fit) {
        std::vector<PointIndex> points;
        for (SetId child : children) points = sorted_union(points, forest_.node(child).points);
        std::vector<DimensionModel> models = fit.models;
        store(points, models, fit.kept_part_function);
        return forest_.add_node(std::move(children), std::move(models));
    }

    PhaseContext& context_;
    PlusForest& forest_;
    struct CachedFit {
        Outcome outcome;
        int level_cap;
    };
    std::unordered_map<Key, CachedFit> fits_;
    std::unordered_map<Key, std::shared_ptr<const PlusRemainder>> remainders_;
    // By (T, S): whether R = T minus S is proved to cost cost(T) (remainder_costs_the_tree).
    std::unordered_map<Key, bool> costs_the_tree_;
    // Per node: the last (victim, thief, best) its branch was walked up to the victim with,
    // without a steal cheaper than best.
    struct Walked {
        SetId victim = PlusForest::kNoParent;
        SetId thief = PlusForest::kNoParent;
        int best = 0;
    };
    std::vector<Walked> walked_;
    std::vector<SetId> walk_;
};

}  // namespace

std::vector<SetId> plus_orphans(const PlusForest& forest, SetId victim, SetId stolen) {
    std::vector<SetId> orphans;
    for (SetId below = stolen; below != victim;) {
        const SetId above = forest.parent(below);
        for (SetId child : forest.node(above).children) {
            if (child != below) orphans.push_back(child);
        }
        below = above;
    }
    std::sort(orphans.begin(), orphans.end());
    return orphans;
}

PlusRemainder plus_remainder(const Dataset& data, const OutputGroup& group,
                             const PlusForest& forest, SetId victim, SetId stolen,
                             const FitContext& fit, RefusalMemory* refusals) {
    PlusRemainder rest;
    rest.orphans = plus_orphans(forest, victim, stolen);
    if (rest.orphans.size() == 1) {
        const PlusNode& orphan = forest.node(rest.orphans.front());
        rest.kind = PlusChange::Remainder::orphan;
        rest.points = orphan.points;
        rest.models = orphan.models;
    } else {
        const PlusNode& tree = forest.node(victim);
        std::vector<SetView> parts;
        for (SetId orphan : rest.orphans) {
            const PlusNode& node = forest.node(orphan);
            parts.push_back(node.view());
            rest.points = sorted_union(rest.points, node.points);
        }
        // The budget is comp_j(T), not the orphans' sum (D.3, kept for fidelity), and T's
        // inputs join the candidates.
        std::vector<int> budgets;
        for (const DimensionModel& model : tree.models) budgets.push_back(model.complexity);
        UnionOutcome refit = search_fit(data, group, parts, rest.points, budgets, &tree.models, fit,
                                        std::numeric_limits<int>::max(), refusals);
        if (refit.mergeable) {
            rest.kind = PlusChange::Remainder::refit;
            rest.models = std::move(refit.models);
            rest.kept_part_function = std::move(refit.kept_part_function);
        } else {
            // T's functions explain a superset of R's points, so they explain R.
            rest.kind = PlusChange::Remainder::fallback;
            rest.models = tree.models;
            rest.kept_part_function.assign(tree.models.size(), true);
        }
    }
    rest.cost = cost_of(rest.models);
    return rest;
}

bool plus_remainder_costs_the_tree(const Dataset& data, const OutputGroup& group,
                                   const PlusForest& forest, SetId victim, SetId stolen,
                                   const FitContext& fit, RefusalMemory* refusals) {
    const std::vector<SetId> orphans = plus_orphans(forest, victim, stolen);
    if (orphans.size() == 1) return false;
    const PlusNode& tree = forest.node(victim);
    std::vector<PointIndex> points;
    for (SetId orphan : orphans) points = sorted_union(points, forest.node(orphan).points);
    for (std::size_t t = 0; t < tree.models.size(); ++t) {
        const int budget = tree.models[t].complexity;
        if (budget <= 1) continue;  // nothing is explained below complexity 1
        const OutputGroup output{{group.outputs[t]}};
        std::vector<std::vector<DimensionModel>> models;
        models.reserve(orphans.size());  // the views below point into it
        std::vector<SetView> parts;
        for (SetId orphan : orphans) {
            const PlusNode& node = forest.node(orphan);
            models.push_back({node.models[t]});
            parts.push_back(SetView{&node.points, &models.back()});
        }
        const std::vector<DimensionModel> hint{tree.models[t]};
        const UnionOutcome lower = search_fit(data, output, parts, points, {budget - 1}, &hint, fit,
                                              std::numeric_limits<int>::max(), refusals);
        if (lower.mergeable || lower.failed_fits > 0) return false;
    }
    return true;
}

void run_plus_phase(PhaseContext& context, PlusForest& forest, PlusPasses passes) {
    PlusRun(context, forest).run(passes);
}

}  // namespace cocotte
