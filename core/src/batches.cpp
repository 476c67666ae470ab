// COCOTTE's next batch with the tag's rollback (../shared/docs/VARIANTS.md B.2), with that page's
// fixes: B(m) is the largest delta of m's whole subtree (D.8), candidates and entries ordered by
// stable ids, never addresses (D.2), and pair keys (distance, smaller id, larger id) (D.4).
#include <algorithm>
#include <limits>
#include <optional>
#include <set>
#include <unordered_map>
#include <vector>

#include <cocotte/phase.hpp>

namespace cocotte {

void MergeHistory::record(SetId a, SetId b, float delta, const PointSet& merged) {
    float bound = delta;
    for (SetId child : {a, b}) {
        if (const Node* node = find(child)) bound = std::max(bound, node->bound);
    }
    nodes_.insert_or_assign(merged.id, Node{{a, b}, delta, bound, merged});
}

void MergeHistory::record_fit(const PointSet& set, std::size_t t) {
    const auto found = nodes_.find(set.id);
    if (found == nodes_.end()) return;
    PointSet& kept = found->second.set;
    if (kept.unfitted.empty() || !kept.unfitted[t]) return;
    kept.models[t] = set.models[t];
    kept.unfitted[t] = false;
    if (std::none_of(kept.unfitted.begin(), kept.unfitted.end(), [](bool u) { return u; })) {
        kept.unfitted.clear();
    }
}

void MergeHistory::record_refusal(SetId a, SetId b) {
    refused_.insert(code(a, b));
}

bool MergeHistory::refused(SetId a, SetId b) const {
    return refused_.count(code(a, b)) != 0;
}

const MergeHistory::Node* MergeHistory::find(SetId id) const {
    const auto found = nodes_.find(id);
    return found == nodes_.end() ? nullptr : &found->second;
}

namespace {

// The candidate pairs of one batch, closest first, as LinkageQueue orders them: single linkage
// over the point distances rounded to float, ties by the smaller id, then the larger. A refused
// pair is not offered again (a side that changes gets a new id). Held as a dense matrix over
// slots, one per candidate at the batch's start (a merge's set takes its first side's slot),
// with each slot's closest open partner: a step scans the slots, a merge one row. A tree of all
// pairs cost a tree operation per live set at every merge (issue 15).
class CandidatePairs {
  public:
    struct Key {
        float distance;
        SetId low;
        SetId high;
        auto operator<=>(const Key&) const = default;
    };

    // `candidates` in id order; `distance(i, j)` the single linkage of candidates i and j. A
    // pair an earlier batch refused is not offered (the same two sets would be refused again).
    template <typename Distance>
    CandidatePairs(const std::vector<SetId>& candidates, const MergeHistory& history,
                   Distance&& distance)
        : history_(history),
          size_(candidates.size()),
          id_(candidates),
          alive_(size_, 1),
          distance_(size_ * size_, 0.0f),
          open_(size_ * size_, 0),
          best_(size_) {
        for (std::size_t i = 0; i < size_; ++i) {
            slot_of_[id_[i]] = i;
            for (std::size_t j = 0; j < i; ++j) {
                const float d = distance(i, j);
                distance_[i * size_ + j] = distance_[j * size_ + i] = d;
                const char open = history.refused(id_[i], id_[j]) ? 0 : 1;
                open_[i * size_ + j] = open_[j * size_ + i] = open;
            }
        }
        for (std::size_t i = 0; i < size_; ++i) rescan(i);
    }

    std::optional<Key> first() const {
        std::optional<Key> least;
        for (std::size_t i = 0; i < size_; ++i) {
            if (alive_[i] && best_[i] && (!least || *best_[i] < *least)) least = best_[i];
        }
        return least;
    }

    void refuse(const Key& key) {
        const std::size_t a = slot_of_.at(key.low);
        const std::size_t b = slot_of_.at(key.high);
        open_[a * size_ + b] = open_[b * size_ + a] = 0;
        rescan(a);
        rescan(b);
    }

    // `merged` replaces `a` and `b`: its distance to a set is the smaller of theirs.
    void merged(SetId a, SetId b, SetId merged) {
        const std::size_t into = slot_of_.at(a);
        const std::size_t gone = slot_of_.at(b);
        slot_of_.erase(a);
        slot_of_.erase(b);
        slot_of_[merged] = into;
        id_[into] = merged;
        alive_[gone] = 0;
        for (std::size_t e = 0; e < size_; ++e) {
            if (!alive_[e] || e == into) continue;
            const float d = std::min(distance_[into * size_ + e], distance_[gone * size_ + e]);
            distance_[into * size_ + e] = distance_[e * size_ + into] = d;
            const char open = history_.refused(merged, id_[e]) ? 0 : 1;
            open_[into * size_ + e] = open_[e * size_ + into] = open;
        }
        rescan(into);
        for (std::size_t e = 0; e < size_; ++e) {
            if (!alive_[e] || e == into) continue;
            // Its closest partner was a side that is gone, or the merged set may be closer.
            if (best_[e] && (best_[e]->low == a || best_[e]->high == a || best_[e]->low == b ||
                             best_[e]->high == b)) {
                rescan(e);
            } else if (open_[e * size_ + into]) {
                const Key key = key_of(e, into);
                if (!best_[e] || key < *best_[e]) best_[e] = key;
            }
        }
    }

  private:
    Key key_of(std::size_t i, std::size_t j) const {
        return Key{distance_[i * size_ + j], std::min(id_[i], id_[j]), std::max(id_[i], id_[j])};
    }

    void rescan(std::size_t i) {
        best_[i].reset();
        for (std::size_t j = 0; j < size_; ++j) {
            if (j == i || !alive_[j] || !open_[i * size_ + j]) continue;
            const Key key = key_of(i, j);
            if (!best_[i] || key < *best_[i]) best_[i] = key;
        }
    }

    const MergeHistory& history_;
    std::size_t size_;
    std::vector<SetId> id_;                           // per slot, its set now
    std::vector<char> alive_;                         // per slot
    std::vector<float> distance_;                     // size_ x size_, by slot
    std::vector<char> open_;                          // size_ x size_: not refused
    std::vector<std::optional<Key>> best_;            // per slot, its least open pair
    std::unordered_map<SetId, std::size_t> slot_of_;  // live set id -> slot
};

struct Entry {
    float delta;
    SetId node;
    auto operator<=>(const Entry&) const = default;
};

class RollbackBatch {
  public:
    RollbackBatch(PhaseContext& context, Partition& partition, std::size_t old_count,
                  std::size_t new_count)
        : context_(context),
          partition_(partition),
          history_(*context.history),
          old_count_(old_count),
          new_count_(new_count) {}

    void run() {
        closest_new_.assign(old_count_, std::numeric_limits<float>::infinity());
        for (PointIndex p = 0; p < old_count_; ++p) {
            for (PointIndex a = static_cast<PointIndex>(old_count_); a < new_count_; ++a) {
                closest_new_[p] =
                    std::min(closest_new_[p], static_cast<float>(context_.distance(p, a)));
            }
        }
        // A learner stopped before this batch (a replay test, partitions_after) adds its points
        // and opens nothing: its sets are those of the step it stopped at, as the trace's.
        if (!context_.out_of_steps()) open_old_sets();
        for (PointIndex a = static_cast<PointIndex>(old_count_); a < new_count_; ++a) {
            partition_.emplace(
                a, PointSet{a, {a}, singleton_models(context_.data, context_.group, a)});
        }
        queue_all_pairs();
        process();
    }

  private:
    // Step 1: the old top-level sets, smallest id first; a node with a new point closer than
    // B(m) is opened (its replay entry recorded, its children looked at in turn), any other set
    // stays a candidate as it is.
    void open_old_sets() {
        std::vector<SetId> stack;
        for (auto it = partition_.rbegin(); it != partition_.rend(); ++it) {
            stack.push_back(it->first);
        }
        Partition kept;
        while (!stack.empty()) {
            const SetId id = stack.back();
            stack.pop_back();
            const MergeHistory::Node* node = history_.find(id);
            const PointSet set = node ? node->set : set_of(id);
            float closest = std::numeric_limits<float>::infinity();
            for (PointIndex p : set.points) closest = std::min(closest, closest_new_[p]);
            RollbackStep step;
            step.group = context_.group_index;
            step.node = id;
            step.distance = closest;
            step.bound = node ? node->bound : 0.0;
            if (node && closest < node->bound) {
                step.kind = RollbackStep::Kind::opened;
                pending_.insert(Entry{node->delta, id});
                for (SetId child : node->children) parent_entry_[child] = id;
                stack.push_back(node->children[1]);
                stack.push_back(node->children[0]);
            } else {
                step.kind = RollbackStep::Kind::kept;
                kept.emplace(id, set);
            }
            if (context_.observer) context_.observer->rollback_step(step);
        }
        partition_ = std::move(kept);
    }

    PointSet set_of(SetId id) const {
        if (const auto found = partition_.find(id); found != partition_.end()) return found->second;
        // A point alone: no merge made it.
        return PointSet{id, {id}, singleton_models(context_.data, context_.group, id)};
    }

    float set_distance(const PointSet& a, const PointSet& b) const {
        double closest = std::numeric_limits<double>::infinity();
        for (PointIndex p : a.points) {
            for (PointIndex q : b.points) closest = std::min(closest, context_.distance(p, q));
        }
        return static_cast<float>(closest);
    }

    void queue_all_pairs() {
        std::vector<SetId> ids;
        std::vector<const PointSet*> sets;
        for (const auto& [id, set] : partition_) {
            ids.push_back(id);
            sets.push_back(&set);
        }
        pairs_.emplace(ids, history_, [&](std::size_t i, std::size_t j) {
            return set_distance(*sets[i], *sets[j]);
        });
    }

    // The pending entry of least (delta, id) whose children are both candidates.
    std::optional<Entry> ready_entry() const {
        for (const Entry& entry : pending_) {
            const MergeHistory::Node& node = *history_.find(entry.node);
            if (partition_.count(node.children[0]) && partition_.count(node.children[1])) {
                return entry;
            }
        }
        return std::nullopt;
    }

    // Step 3: replays and pairs in ascending key order, a replay first on equal keys.
    void process() {
        const std::size_t candidates = partition_.size();
        while (!context_.out_of_steps()) {
            const std::optional<Entry> entry = ready_entry();
            const std::optional<CandidatePairs::Key> pair = pairs_->first();
            if (entry && (!pair || entry->delta <= pair->distance)) {
                validate(*entry);
            } else if (pair) {
                try_pair(*pair);
            } else {
                break;
            }
            report_progress(candidates);
        }
    }

    // The rows learned so far, this batch's counted by the share of its candidates merged: a
    // batch can take long (the tag's rule reopens whole trees), and one batch per row even more.
    void report_progress(std::size_t candidates) const {
        if (!context_.observer) return;
        const double merged = static_cast<double>(candidates - partition_.size()) /
                              static_cast<double>(std::max<std::size_t>(candidates, 2) - 1);
        const double rows =
            static_cast<double>(old_count_) + merged * static_cast<double>(new_count_ - old_count_);
        context_.observer->progress("batches", rows / static_cast<double>(context_.data.size()));
    }

    // The old node replaces its children, with its old functions and no refit: a step, as a
    // merge is (it changes the sets).
    void validate(const Entry& entry) {
        ++context_.steps_taken;
        pending_.erase(entry);
        const MergeHistory::Node& node = *history_.find(entry.node);
        partition_.erase(node.children[0]);
        partition_.erase(node.children[1]);
        partition_.emplace(node.set.id, node.set);
        requeue(node.children[0], node.children[1], node.set.id);
        RollbackStep step;
        step.group = context_.group_index;
        step.kind = RollbackStep::Kind::validated;
        step.node = entry.node;
        step.distance = entry.delta;
        if (context_.observer) context_.observer->rollback_step(step);
    }

    void try_pair(const CandidatePairs::Key& key) {
        const auto merged = attempt_merge(context_, partition_, key.low, key.high, key.distance);
        if (!merged) {
            pairs_->refuse(key);
            return;
        }
        requeue(key.low, key.high, *merged);
        for (SetId side : {key.low, key.high}) roll_back_entry_of(side, *merged);
    }

    // `merged` replaced `a` and `b` among the candidates: their pairs leave the queue, its own
    // join it, at the single-linkage distance (the smaller of theirs).
    void requeue(SetId a, SetId b, SetId merged) { pairs_->merged(a, b, merged); }

    // `child` was consumed by `consumer` before its old merge could be replayed: that entry is
    // dropped, and every entry above it (its node can never be a candidate now).
    void roll_back_entry_of(SetId child, SetId consumer) {
        for (auto parent = parent_entry_.find(child); parent != parent_entry_.end();
             parent = parent_entry_.find(child)) {
            const SetId entry_id = parent->second;
            const auto entry = std::find_if(pending_.begin(), pending_.end(),
                                            [&](const Entry& e) { return e.node == entry_id; });
            if (entry == pending_.end()) return;  // validated or dropped already
            pending_.erase(entry);
            RollbackStep step;
            step.group = context_.group_index;
            step.kind = RollbackStep::Kind::rolled_back;
            step.node = entry_id;
            step.child = child;
            step.consumer = consumer;
            if (context_.observer) context_.observer->rollback_step(step);
            consumer = entry_id;
            child = entry_id;
        }
    }

    PhaseContext& context_;
    Partition& partition_;
    const MergeHistory& history_;
    std::size_t old_count_;
    std::size_t new_count_;
    std::vector<float> closest_new_;       // per old point, its closest new point
    std::set<Entry> pending_;              // replay entries not validated or dropped yet
    std::map<SetId, SetId> parent_entry_;  // an opened node's child -> that node
    std::optional<CandidatePairs> pairs_;  // made once the candidates are known
};

}  // namespace

void run_rollback_batch(PhaseContext& context, Partition& partition, std::size_t old_count,
                        std::size_t new_count) {
    if (new_count <= old_count) return;  // an empty batch changes nothing
    RollbackBatch(context, partition, old_count, new_count).run();
}

}  // namespace cocotte
