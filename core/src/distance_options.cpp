// The set distance's metric by name, as the command line and the model file spell it.
#include <cocotte/distance_options.hpp>

namespace cocotte {

std::string to_string(Metric metric) {
    return metric == Metric::euclidean ? "euclidean" : "manhattan";
}

std::optional<Metric> parse_metric(const std::string& text) {
    if (text == "euclidean" || text == "l2") return Metric::euclidean;
    if (text == "manhattan" || text == "l1") return Metric::manhattan;
    return std::nullopt;
}

}  // namespace cocotte
