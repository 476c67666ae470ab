// How the learner measures the distance between points: the metric and the coordinates.
#pragma once

#include <optional>
#include <string>

namespace cocotte {

enum class Metric { euclidean, manhattan };

// The default, L1 over the inputs and the group's outputs (the authors' choice), gave the
// paper's four models on arm-2016 where the other settings left artifacts (README, "Distance").
struct DistanceOptions {
    Metric metric = Metric::manhattan;
    bool use_outputs = true;  // also count the group's output values
};

std::string to_string(Metric metric);
std::optional<Metric> parse_metric(const std::string& text);

}  // namespace cocotte
