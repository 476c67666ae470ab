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
    const auto pa = coordinates_.col(a);
    const auto pb = coordinates_.col(b);
    if (metric_ == Metric::euclidean) return (pa - pb).norm();
    return (pa - pb).cwiseAbs().sum();
}

LinkageQueue::LinkageQueue(const PointDistance& distance)
    : slots_(static_cast<std::size_t>(distance.size())), live_count_(slots_) {
    if (slots_ > 200000) throw std::length_error("too many points for the linkage matrix");
    distances_.resize(slots_ * (slots_ - (slots_ > 0 ? 1 : 0)) / 2);
    id_of_slot_.resize(slots_);
    slot_of_id_.resize(slots_);
    live_.assign(slots_, 1);
    nearest_.assign(slots_, kNone);
    nearest_distance_.assign(slots_, std::numeric_limits<float>::infinity());
    for (Slot i = 0; i < slots_; ++i) {
        id_of_slot_[i] = i;
        slot_of_id_[i] = i;
        for (Slot j = i + 1; j < slots_; ++j) at(i, j) = static_cast<float>(distance(i, j));
    }
    for (Slot i = 0; i < slots_; ++i) find_nearest(i);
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
    const SetId id = id_of_slot_[s];
    for (Slot t = 0; t < slots_; ++t) {
        if (t == s || !live_[t]) continue;
        const float d = at(s, t);
        if (best != kNone && !better(d, id, id_of_slot_[t], best_distance, id, id_of_slot_[best])) {
            continue;
        }
        if (is_refused(id, id_of_slot_[t])) continue;
        best = t;
        best_distance = d;
    }
    nearest_[s] = best;
    nearest_distance_[s] = best_distance;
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
    for (Slot t = 0; t < slots_; ++t) {
        if (!live_[t] || t == sa || t == sb) continue;
        at(sa, t) = std::min(at(sa, t), at(sb, t));
    }
    live_[sb] = 0;
    --live_count_;
    nearest_[sb] = kNone;
    id_of_slot_[sa] = merged_id;
    if (slot_of_id_.size() <= merged_id) slot_of_id_.resize(merged_id + 1, kNone);
    slot_of_id_[merged_id] = sa;
    find_nearest(sa);
    for (Slot t = 0; t < slots_; ++t) {
        if (!live_[t] || t == sa) continue;
        if (nearest_[t] == sa || nearest_[t] == sb || nearest_[t] == kNone) {
            find_nearest(t);
        } else if (better(at(t, sa), id_of_slot_[t], merged_id, nearest_distance_[t],
                          id_of_slot_[t], id_of_slot_[nearest_[t]])) {
            nearest_[t] = sa;
            nearest_distance_[t] = at(t, sa);
        }
    }
}

void LinkageQueue::refused(SetId a, SetId b) {
    if (a > b) std::swap(a, b);
    refused_.insert((std::uint64_t{a} << 32) | b);
    find_nearest(slot_of_id_.at(a));
    find_nearest(slot_of_id_.at(b));
}

}  // namespace cocotte
