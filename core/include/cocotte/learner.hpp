// The COCOTTE pipeline: merging, artifact elimination, then the domain classifier.
#pragma once

#include <cstdint>
#include <memory>

#include <cocotte/cancelled.hpp>
#include <cocotte/dataset.hpp>
#include <cocotte/fit.hpp>
#include <cocotte/learn_options.hpp>
#include <cocotte/learn_stats.hpp>
#include <cocotte/model.hpp>
#include <cocotte/observer.hpp>
#include <cocotte/partition.hpp>
#include <stdexcept>
#include <vector>

namespace cocotte {

// Throws std::invalid_argument for an invalid dataset or options, LearnCancelled when the
// observer asked to stop.
Model learn(const Dataset& data, const LearnOptions& options, LearnObserver* observer = nullptr,
            LearnStats* stats = nullptr);

// The sets of every output group after the first `steps` steps (merge attempts, artifact
// attempts, classifier trainings, in the learner's order): what a learner stopped there holds.
std::vector<Partition> partitions_after(const Dataset& data, const LearnOptions& options,
                                        std::size_t steps);

}  // namespace cocotte
