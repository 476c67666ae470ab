// Point distances and the single-linkage candidate queues: over a kd-tree of the points, and over
// the matrix of set distances for few points.
#include <cocotte/linkage.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace cocotte {

PointDistance::PointDistance(const Dataset& data, const OutputGroup& group, DistanceOptions options)
    : metric_(options.metric) {
    const Eigen::Index n = data.inputs.rows();
    const Eigen::Index extra =
        options.use_outputs ? static_cast<Eigen::Index>(group.outputs.size()) : 0;
    // One column per point, so that a point's coordinates are contiguous.
    coordinates_.resize(data.inputs.cols() + extra, n);
    coordinates_.topRows(data.inputs.cols()) = data.inputs.transpose();
    for (Eigen::Index k = 0; k < extra; ++k) {
        coordinates_.row(data.inputs.cols() + k) =
            data.outputs.col(static_cast<Eigen::Index>(group.outputs[k])).transpose();
    }
    // No distance exceeds the sum of the coordinates' spans; the queues round distances to
    // float, and one rounded to infinity has no place in their order.
    if (n > 0) {
        const double span =
            (coordinates_.rowwise().maxCoeff() - coordinates_.rowwise().minCoeff()).sum();
        if (!(span <= static_cast<double>(std::numeric_limits<float>::max()))) {
            char text[32];
            std::snprintf(text, sizeof text, "%.3g", span);
            throw std::invalid_argument(
                "the points' coordinates span " + std::string(text) +
                " in all, beyond the largest single-precision distance (3.4e38): rescale the "
                "data (every value within +-1e30)");
        }
    }
}

double PointDistance::operator()(PointIndex a, PointIndex b) const {
    const Eigen::Index dims = coordinates_.rows();
    const double* pa = coordinates_.data() + static_cast<std::size_t>(a) * dims;
    const double* pb = coordinates_.data() + static_cast<std::size_t>(b) * dims;
    double sum = 0.0;
    if (metric_ == Metric::euclidean) {
        for (Eigen::Index k = 0; k < dims; ++k) sum += (pa[k] - pb[k]) * (pa[k] - pb[k]);
        return std::sqrt(sum);
    }
    for (Eigen::Index k = 0; k < dims; ++k) sum += std::abs(pa[k] - pb[k]);
    return sum;
}

void PointDistance::distances_from(PointIndex a, PointIndex first, std::size_t count, float* out,
                                   std::vector<double>& sums) const {
    const auto dims = static_cast<std::size_t>(coordinates_.rows());
    const double* pa = coordinates_.data() + static_cast<std::size_t>(a) * dims;
    const double* points = coordinates_.data() + static_cast<std::size_t>(first) * dims;
    sums.assign(count, 0.0);
    // Coordinate by coordinate over all the points: the sums do not wait on each other.
    for (std::size_t k = 0; k < dims; ++k) {
        const double x = pa[k];
        const double* column = points + k;
        if (metric_ == Metric::euclidean) {
            for (std::size_t j = 0; j < count; ++j) {
                const double t = x - column[j * dims];
                sums[j] += t * t;
            }
        } else {
            for (std::size_t j = 0; j < count; ++j) sums[j] += std::abs(x - column[j * dims]);
        }
    }
    for (std::size_t j = 0; j < count; ++j) {
        out[j] = static_cast<float>(metric_ == Metric::euclidean ? std::sqrt(sums[j]) : sums[j]);
    }
}

namespace {

constexpr std::uint32_t kLeafSize = 8;

// Both queues refuse a run this large, with the same words, whichever the wrapper picks.
void refuse_too_many_points(std::size_t n) {
    if (n > kMaxLinkagePoints) {
        throw std::invalid_argument("learning takes at most " + std::to_string(kMaxLinkagePoints) +
                                    " points per run (" + std::to_string(n) +
                                    " given): beyond that a run takes hours (its LP solves grow "
                                    "about as n^1.5); take fewer with --points");
    }
}

}  // namespace

// The best partner of one point: the smallest (float distance, set id) over the points of
// other sets that are not refused with the point's set.
struct TreeLinkageQueue::Search {
    PointIndex point;
    const double* x;
    PointIndex root;
    SetId id;
    bool may_be_refused;
    bool found = false;
    float distance = std::numeric_limits<float>::infinity();
    SetId partner = 0;
    // The smallest distance a skipped refused partner could have had.
    float skipped = std::numeric_limits<float>::infinity();

    bool improves(float d, SetId other) const {
        return !found || d < distance || (d == distance && other < partner);
    }
};

// Heap order: the smallest key on top; the point only makes the order total.
bool TreeLinkageQueue::entry_after(const Entry& a, const Entry& b) {
    if (a.distance != b.distance) return a.distance > b.distance;
    if (a.low != b.low) return a.low > b.low;
    if (a.high != b.high) return a.high > b.high;
    return a.point > b.point;
}

TreeLinkageQueue::TreeLinkageQueue(const PointDistance& distance)
    : distance_(distance),
      dims_(static_cast<std::size_t>(distance.coordinates().rows())),
      live_count_(distance.size()) {
    const std::size_t n = distance.size();
    refuse_too_many_points(n);
    order_.resize(n);
    parent_.resize(n);
    size_.assign(n, 1);
    id_of_root_.resize(n);
    root_of_id_.resize(n);
    version_.assign(n, 0);
    flagged_.assign(n, 0);
    flagged_of_root_.resize(n);
    refusals_of_id_.assign(n, 0);
    for (PointIndex p = 0; p < n; ++p) {
        order_[p] = p;
        parent_[p] = p;
        id_of_root_[p] = p;
        root_of_id_[p] = p;
    }
    if (n > 0) {
        nodes_.reserve(2 * (n / kLeafSize + 1));
        build(0, static_cast<std::uint32_t>(n));
    }
    heap_.reserve(2 * n);
    for (PointIndex p = 0; p < n; ++p) rescan(p);
    settle();
}

std::uint32_t TreeLinkageQueue::build(std::uint32_t begin, std::uint32_t end) {
    const auto index = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back(Node{begin, end, kLeaf, kLeaf, false, 0});
    const Eigen::MatrixXd& c = distance_.coordinates();
    box_.resize(box_.size() + 2 * dims_);
    double* lo = box_.data() + static_cast<std::size_t>(index) * 2 * dims_;
    double* hi = lo + dims_;
    std::size_t widest = 0;
    for (std::size_t k = 0; k < dims_; ++k) {
        lo[k] = std::numeric_limits<double>::infinity();
        hi[k] = -std::numeric_limits<double>::infinity();
        for (std::uint32_t i = begin; i < end; ++i) {
            const double v = c(static_cast<Eigen::Index>(k), order_[i]);
            lo[k] = std::min(lo[k], v);
            hi[k] = std::max(hi[k], v);
        }
        if (hi[k] - lo[k] > hi[widest] - lo[widest]) widest = k;
    }
    // Duplicate points are split too (by index): a large leaf would be scanned whole by every
    // search that reaches it.
    if (end - begin <= kLeafSize || dims_ == 0) {
        nodes_[index].uniform = end - begin == 1;
        nodes_[index].min_id = *std::min_element(order_.begin() + begin, order_.begin() + end);
        return index;
    }
    const std::uint32_t middle = begin + (end - begin) / 2;
    const auto dim = static_cast<Eigen::Index>(widest);
    // The index breaks coordinate ties, so that the tree does not depend on the sort.
    std::nth_element(order_.begin() + begin, order_.begin() + middle, order_.begin() + end,
                     [&](PointIndex a, PointIndex b) {
                         const double va = c(dim, a), vb = c(dim, b);
                         return va != vb ? va < vb : a < b;
                     });
    const std::uint32_t left = build(begin, middle);
    const std::uint32_t right = build(middle, end);
    nodes_[index].left = left;
    nodes_[index].right = right;
    nodes_[index].min_id = std::min(nodes_[left].min_id, nodes_[right].min_id);
    return index;
}

// Computed term by term in PointDistance's order: every operation is monotone, so the bound
// never exceeds the distance PointDistance computes for a point in the box. The small margin
// keeps that true should the compiler fuse multiplications and additions differently.
float TreeLinkageQueue::lower_bound(std::uint32_t node, const double* x) const {
    const double* lo = box_.data() + static_cast<std::size_t>(node) * 2 * dims_;
    const double* hi = lo + dims_;
    double sum = 0.0;
    if (distance_.metric() == Metric::euclidean) {
        for (std::size_t k = 0; k < dims_; ++k) {
            const double t = x[k] < lo[k] ? lo[k] - x[k] : (x[k] > hi[k] ? x[k] - hi[k] : 0.0);
            sum += t * t;
        }
        sum = std::sqrt(sum);
    } else {
        for (std::size_t k = 0; k < dims_; ++k) {
            sum += x[k] < lo[k] ? lo[k] - x[k] : (x[k] > hi[k] ? x[k] - hi[k] : 0.0);
        }
    }
    return static_cast<float>(sum * (1.0 - 1e-12));
}

PointIndex TreeLinkageQueue::find(PointIndex p) {
    PointIndex root = p;
    while (parent_[root] != root) root = parent_[root];
    while (parent_[p] != root) {
        const PointIndex next = parent_[p];
        parent_[p] = root;
        p = next;
    }
    return root;
}

bool TreeLinkageQueue::is_refused(SetId a, SetId b) const {
    if (a > b) std::swap(a, b);
    return refused_.count((std::uint64_t{a} << 32) | b) > 0;
}

void TreeLinkageQueue::search(std::uint32_t index, float bound, Search& s) {
    Node& node = nodes_[index];
    // Ids only grow, so a stale smallest id still bounds the node's keys from below.
    if (!s.improves(bound, node.min_id)) return;
    if (!node.uniform && node.left != kLeaf && nodes_[node.left].uniform &&
        nodes_[node.right].uniform &&
        find(order_[nodes_[node.left].begin]) == find(order_[nodes_[node.right].begin])) {
        node.uniform = true;
    }
    if (node.uniform) {
        const PointIndex root = find(order_[node.begin]);
        if (root == s.root) return;
        const SetId other = id_of_root_[root];
        node.min_id = other;
        if (!s.improves(bound, other)) return;
        if (s.may_be_refused && is_refused(s.id, other)) {
            s.skipped = std::min(s.skipped, bound);
            return;
        }
        if (node.left == kLeaf) {
            for (std::uint32_t i = node.begin; i < node.end; ++i) {
                const auto d = static_cast<float>(distance_(s.point, order_[i]));
                if (s.improves(d, other)) {
                    s.found = true;
                    s.distance = d;
                    s.partner = other;
                }
            }
            return;
        }
    } else if (node.left == kLeaf) {
        bool uniform = true;
        const PointIndex first = find(order_[node.begin]);
        SetId min_id = std::numeric_limits<SetId>::max();
        for (std::uint32_t i = node.begin; i < node.end; ++i) {
            const PointIndex root = find(order_[i]);
            if (root != first) uniform = false;
            const SetId other = id_of_root_[root];
            min_id = std::min(min_id, other);
            if (root == s.root) continue;
            const auto d = static_cast<float>(distance_(s.point, order_[i]));
            if (!s.improves(d, other)) continue;
            if (s.may_be_refused && is_refused(s.id, other)) {
                s.skipped = std::min(s.skipped, d);
                continue;
            }
            s.found = true;
            s.distance = d;
            s.partner = other;
        }
        node.uniform = uniform;
        node.min_id = min_id;
        return;
    }
    // The child with the smaller key bound first, so that its best prunes more of the other.
    std::uint32_t near = node.left, far = node.right;
    float near_bound = lower_bound(near, s.x), far_bound = lower_bound(far, s.x);
    if (far_bound < near_bound ||
        (far_bound == near_bound && nodes_[far].min_id < nodes_[near].min_id)) {
        std::swap(near, far);
        std::swap(near_bound, far_bound);
    }
    search(near, near_bound, s);
    search(far, far_bound, s);
    if (!node.uniform) node.min_id = std::min(nodes_[near].min_id, nodes_[far].min_id);
}

TreeLinkageQueue::Search TreeLinkageQueue::best_partner(PointIndex p) {
    const PointIndex root = find(p);
    Search s{p, distance_.coordinates().data() + static_cast<std::size_t>(p) * dims_, root,
             id_of_root_[root], refusals_of_id_[id_of_root_[root]] > 0};
    if (!nodes_.empty()) search(0, lower_bound(0, s.x), s);
    if (!flagged_[p] && s.skipped != std::numeric_limits<float>::infinity() &&
        (!s.found || s.skipped <= s.distance)) {
        flagged_[p] = 1;
        flagged_of_root_[root].push_back(p);
    }
    return s;
}

void TreeLinkageQueue::rescan(PointIndex p) {
    const Search s = best_partner(p);
    const std::uint32_t version = ++version_[p];
    if (!s.found) return;
    heap_.push_back(
        Entry{s.distance, std::min(s.id, s.partner), std::max(s.id, s.partner), p, version});
    std::push_heap(heap_.begin(), heap_.end(), entry_after);
}

// Drops or raises stale entries until the top one is exact: it is then the best pair, since
// every live pair keeps, at one of its closest point pairs, an entry no larger than its key.
// Keys only grow (sets grow, ids grow, refusals add) except where a refused partner merges into
// a new set; the point at the other end of that closest pair searched after both sides existed,
// or is flagged and searches again when its own set merges.
void TreeLinkageQueue::settle() {
    if (heap_.size() > 4 * version_.size() + 1024) {
        std::erase_if(heap_, [&](const Entry& e) { return e.version != version_[e.point]; });
        std::make_heap(heap_.begin(), heap_.end(), entry_after);
    }
    top_.reset();
    while (!heap_.empty()) {
        const Entry top = heap_.front();
        if (top.version == version_[top.point]) {
            const Search s = best_partner(top.point);
            if (s.found && s.distance == top.distance && std::min(s.id, s.partner) == top.low &&
                std::max(s.id, s.partner) == top.high) {
                top_ = Candidate{top.low, top.high, static_cast<double>(top.distance)};
                return;
            }
            std::pop_heap(heap_.begin(), heap_.end(), entry_after);
            heap_.pop_back();
            const std::uint32_t version = ++version_[top.point];
            if (s.found) {
                heap_.push_back(Entry{s.distance, std::min(s.id, s.partner),
                                      std::max(s.id, s.partner), top.point, version});
                std::push_heap(heap_.begin(), heap_.end(), entry_after);
            }
            continue;
        }
        std::pop_heap(heap_.begin(), heap_.end(), entry_after);
        heap_.pop_back();
    }
}

void TreeLinkageQueue::merged(SetId a, SetId b, SetId merged_id) {
    PointIndex ra = root_of_id_.at(a);
    PointIndex rb = root_of_id_.at(b);
    if (size_[ra] < size_[rb]) std::swap(ra, rb);
    parent_[rb] = ra;
    size_[ra] += size_[rb];
    id_of_root_[ra] = merged_id;
    if (root_of_id_.size() <= merged_id) {
        root_of_id_.resize(merged_id + 1, 0);
        refusals_of_id_.resize(merged_id + 1, 0);
    }
    root_of_id_[merged_id] = ra;
    --live_count_;
    // Their searches skipped partners refused with a or b, which the union may now take.
    std::vector<PointIndex> again = std::move(flagged_of_root_[ra]);
    again.insert(again.end(), flagged_of_root_[rb].begin(), flagged_of_root_[rb].end());
    flagged_of_root_[ra].clear();
    flagged_of_root_[rb] = {};
    std::sort(again.begin(), again.end());
    for (PointIndex p : again) flagged_[p] = 0;
    for (PointIndex p : again) rescan(p);
    settle();
}

void TreeLinkageQueue::refused(SetId a, SetId b) {
    if (a > b) std::swap(a, b);
    refused_.insert((std::uint64_t{a} << 32) | b);
    ++refusals_of_id_.at(a);
    ++refusals_of_id_.at(b);
    settle();
}

DenseLinkageQueue::DenseLinkageQueue(const PointDistance& distance)
    : slots_(distance.size()), live_count_(slots_) {
    distances_.resize(slots_ * (slots_ - (slots_ > 0 ? 1 : 0)) / 2);
    id_of_slot_.resize(slots_);
    slot_of_id_.resize(slots_);
    live_.assign(slots_, 1);
    nearest_.assign(slots_, kNone);
    nearest_distance_.assign(slots_, std::numeric_limits<float>::infinity());
    nearest_ties_.assign(slots_, 0);
    for (Slot i = 0; i < slots_; ++i) {
        id_of_slot_[i] = i;
        slot_of_id_[i] = i;
    }
    const auto take = [this](Slot s, Slot partner, float d) {
        if (d < nearest_distance_[s]) {
            nearest_distance_[s] = d;
            nearest_[s] = partner;
            nearest_ties_[s] = 1;
        } else if (d == nearest_distance_[s]) {
            ++nearest_ties_[s];  // the first of equal distances has the smaller id
        }
    };
    float* cell = distances_.data();
    std::vector<double> sums;
    for (Slot i = 0; i < slots_; ++i) {
        distance.distances_from(i, i + 1, slots_ - i - 1, cell, sums);
        for (Slot j = i + 1; j < slots_; ++j, ++cell) {
            take(i, j, *cell);
            take(j, i, *cell);
        }
    }
}

float& DenseLinkageQueue::at(Slot i, Slot j) {
    if (i > j) std::swap(i, j);
    return distances_[static_cast<std::size_t>(i) * (2 * slots_ - i - 1) / 2 + (j - i - 1)];
}

bool DenseLinkageQueue::is_refused(SetId a, SetId b) const {
    if (a > b) std::swap(a, b);
    return refused_.count((std::uint64_t{a} << 32) | b) > 0;
}

namespace {

// The order of pair keys (distance, smaller id, larger id).
bool key_before(float d1, SetId a1, SetId b1, float d2, SetId a2, SetId b2) {
    if (a1 > b1) std::swap(a1, b1);
    if (a2 > b2) std::swap(a2, b2);
    if (d1 != d2) return d1 < d2;
    if (a1 != a2) return a1 < a2;
    return b1 < b2;
}

}  // namespace

std::optional<LinkageCandidate> DenseLinkageQueue::next() const {
    Slot best = kNone;
    for (Slot s = 0; s < slots_; ++s) {
        if (!live_[s] || nearest_[s] == kNone) continue;
        if (best == kNone ||
            key_before(nearest_distance_[s], id_of_slot_[s], id_of_slot_[nearest_[s]],
                       nearest_distance_[best], id_of_slot_[best], id_of_slot_[nearest_[best]])) {
            best = s;
        }
    }
    if (best == kNone) return std::nullopt;
    SetId a = id_of_slot_[best];
    SetId b = id_of_slot_[nearest_[best]];
    if (a > b) std::swap(a, b);
    return LinkageCandidate{a, b, static_cast<double>(nearest_distance_[best])};
}

void DenseLinkageQueue::merged(SetId a, SetId b, SetId merged_id) {
    const Slot sa = slot_of_id_.at(a);
    const Slot sb = slot_of_id_.at(b);
    live_[sb] = 0;
    --live_count_;
    nearest_[sb] = kNone;
    id_of_slot_[sa] = merged_id;
    if (slot_of_id_.size() <= merged_id) slot_of_id_.resize(merged_id + 1, kNone);
    slot_of_id_[merged_id] = sa;
    std::vector<Slot> rescan;
    for (Slot t = 0; t < slots_; ++t) {
        if (!live_[t] || t == sa) continue;
        const float da = at(sa, t);
        const float db = at(sb, t);
        const float d = std::min(da, db);
        at(sa, t) = d;
        const Slot previous = nearest_[t];
        // The union is refused with nobody: it can come closer than t's nearest.
        if (previous == kNone || d < nearest_distance_[t]) {
            nearest_[t] = sa;
            nearest_distance_[t] = d;
            nearest_ties_[t] = 1;
            continue;
        }
        if (d > nearest_distance_[t]) continue;
        // At t's nearest distance: the union replaces whichever of a and b counted there.
        const SetId t_id = id_of_slot_[t];
        std::uint32_t ties = nearest_ties_[t] + 1;
        if (da == d && !is_refused(t_id, a)) --ties;
        if (db == d && !is_refused(t_id, b)) --ties;
        nearest_ties_[t] = ties;
        if (previous == sa || previous == sb) {
            // The union's id is the largest: among other ties it loses, so search again.
            if (ties == 1) {
                nearest_[t] = sa;
            } else {
                rescan.push_back(t);
            }
        } else if (key_before(d, t_id, merged_id, nearest_distance_[t], t_id,
                              id_of_slot_[previous])) {
            nearest_[t] = sa;
        }
    }
    find_nearest(sa);
    for (Slot t : rescan) find_nearest(t);
}

void DenseLinkageQueue::refused(SetId a, SetId b) {
    if (a > b) std::swap(a, b);
    refused_.insert((std::uint64_t{a} << 32) | b);
    find_nearest(slot_of_id_.at(a));
    find_nearest(slot_of_id_.at(b));
}

void DenseLinkageQueue::find_nearest(Slot s) {
    Slot best = kNone;
    float best_distance = std::numeric_limits<float>::infinity();
    std::uint32_t ties = 0;
    const SetId id = id_of_slot_[s];
    for (Slot t = 0; t < slots_; ++t) {
        if (t == s || !live_[t]) continue;
        const float d = at(s, t);
        if (d > best_distance) continue;
        if (is_refused(id, id_of_slot_[t])) continue;
        if (d < best_distance) {
            best = t;
            best_distance = d;
            ties = 1;
        } else {
            ++ties;
            if (key_before(d, id, id_of_slot_[t], best_distance, id, id_of_slot_[best])) best = t;
        }
    }
    nearest_[s] = best;
    nearest_distance_[s] = best_distance;
    nearest_ties_[s] = ties;
}

namespace {

std::variant<DenseLinkageQueue, TreeLinkageQueue> queue_for(const PointDistance& distance) {
    const std::size_t n = distance.size();
    refuse_too_many_points(n);
    if (n <= kDenseLinkagePoints) {
        return std::variant<DenseLinkageQueue, TreeLinkageQueue>(
            std::in_place_type<DenseLinkageQueue>, distance);
    }
    return std::variant<DenseLinkageQueue, TreeLinkageQueue>(std::in_place_type<TreeLinkageQueue>,
                                                             distance);
}

}  // namespace

LinkageQueue::LinkageQueue(const PointDistance& distance) : queue_(queue_for(distance)) {}

}  // namespace cocotte
