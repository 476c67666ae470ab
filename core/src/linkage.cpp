// Point distances and the single-linkage candidate queue over a condensed distance matrix.
#include <cocotte/linkage.hpp>

#include <cmath>
#include <stdexcept>

namespace cocotte {

std::string to_string(Metric metric) {
    return metric == Metric::euclidean ? "euclidean" : "manhattan";
}

std::optional<Metric> parse_metric(const std::string& text) {
    if (text == "euclidean" || text == "l2") return Metric::euclidean;
    if (text == "manhattan" || text == "l1") return Metric::manhattan;
    return std::nullopt;
}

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

LinkageQueue::LinkageQueue(const PointDistance& distance)
    : slots_(static_cast<std::size_t>(distance.size())), live_count_(slots_) {
    if (slots_ > kMaxLinkagePoints) {
        throw std::invalid_argument(
            "learning takes at most " + std::to_string(kMaxLinkagePoints) + " points per run (" +
            std::to_string(slots_) +
            " given): the closest-pair queue keeps every pairwise "
            "distance (n^2/2 floats, 3.2 GB at the limit); take fewer with --points");
    }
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
    // One pass over the pairs fills the matrix and every point's nearest neighbour: partners
    // come in increasing id order and only a strictly smaller distance replaces the best, so
    // ties go to the smaller id, as find_nearest would choose.
    float* cell = distances_.data();
    for (Slot i = 0; i < slots_; ++i) {
        for (Slot j = i + 1; j < slots_; ++j, ++cell) {
            const float d = static_cast<float>(distance(i, j));
            *cell = d;
            update_initial_nearest(i, j, d);
            update_initial_nearest(j, i, d);
        }
    }
}

void LinkageQueue::update_initial_nearest(Slot s, Slot partner, float d) {
    if (d < nearest_distance_[s]) {
        nearest_distance_[s] = d;
        nearest_[s] = partner;
        nearest_ties_[s] = 1;
    } else if (d == nearest_distance_[s]) {
        ++nearest_ties_[s];
    }
}

float& LinkageQueue::at(Slot i, Slot j) {
    if (i > j) std::swap(i, j);
    return distances_[static_cast<std::size_t>(i) * (2 * slots_ - i - 1) / 2 + (j - i - 1)];
}

float LinkageQueue::at(Slot i, Slot j) const {
    if (i > j) std::swap(i, j);
    return distances_[static_cast<std::size_t>(i) * (2 * slots_ - i - 1) / 2 + (j - i - 1)];
}

bool LinkageQueue::is_refused(SetId a, SetId b) const {
    if (a > b) std::swap(a, b);
    return refused_.count((std::uint64_t{a} << 32) | b) > 0;
}

bool LinkageQueue::better(float d1, SetId a1, SetId b1, float d2, SetId a2, SetId b2) const {
    if (a1 > b1) std::swap(a1, b1);
    if (a2 > b2) std::swap(a2, b2);
    if (d1 != d2) return d1 < d2;
    if (a1 != a2) return a1 < a2;
    return b1 < b2;
}

void LinkageQueue::find_nearest(Slot s) {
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
            if (better(d, id, id_of_slot_[t], best_distance, id, id_of_slot_[best])) best = t;
        }
    }
    nearest_[s] = best;
    nearest_distance_[s] = best_distance;
    nearest_ties_[s] = ties;
}

std::optional<LinkageQueue::Candidate> LinkageQueue::next() const {
    Slot best = kNone;
    for (Slot s = 0; s < slots_; ++s) {
        if (!live_[s] || nearest_[s] == kNone) continue;
        if (best == kNone ||
            better(nearest_distance_[s], id_of_slot_[s], id_of_slot_[nearest_[s]],
                   nearest_distance_[best], id_of_slot_[best], id_of_slot_[nearest_[best]])) {
            best = s;
        }
    }
    if (best == kNone) return std::nullopt;
    SetId a = id_of_slot_[best];
    SetId b = id_of_slot_[nearest_[best]];
    if (a > b) std::swap(a, b);
    return Candidate{a, b, static_cast<double>(nearest_distance_[best])};
}

void LinkageQueue::merged(SetId a, SetId b, SetId merged_id) {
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
        if (previous == kNone || d < nearest_distance_[t]) {
            nearest_[t] = sa;
            nearest_distance_[t] = d;
            nearest_ties_[t] = 1;
            continue;
        }
        if (d > nearest_distance_[t]) continue;
        // d equals t's best distance: a and b leave the tied partners, the union joins them.
        const SetId t_id = id_of_slot_[t];
        std::uint32_t ties = nearest_ties_[t] + 1;
        if (da == d && !is_refused(t_id, a)) --ties;
        if (db == d && !is_refused(t_id, b)) --ties;
        nearest_ties_[t] = ties;
        if (previous == sa || previous == sb) {
            // The best partner is gone; the union replaces it unless others tie with it.
            if (ties == 1) {
                nearest_[t] = sa;
            } else {
                rescan.push_back(t);
            }
        } else if (better(d, t_id, merged_id, nearest_distance_[t], t_id, id_of_slot_[previous])) {
            nearest_[t] = sa;
        }
    }
    find_nearest(sa);
    for (Slot t : rescan) find_nearest(t);
}

void LinkageQueue::refused(SetId a, SetId b) {
    if (a > b) std::swap(a, b);
    refused_.insert((std::uint64_t{a} << 32) | b);
    find_nearest(slot_of_id_.at(a));
    find_nearest(slot_of_id_.at(b));
}

}  // namespace cocotte
