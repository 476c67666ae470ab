// libFuzzer target: cocotte::make_dataset on a fuzzed structure and CSV pair.
// The input is the structure text, one NUL byte, then the CSV text. Bad input must end in
// InputError only; a dataset that is built must validate, select its points correctly and,
// when small, merge all its points in the linkage queue (a value near the float range once
// made a distance infinite there, and the queue read outside its slots).
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <cocotte/io.hpp>
#include <cocotte/linkage.hpp>

#include "fuzz_check.hpp"

namespace {

void check_dataset(const cocotte::Structure& structure, const cocotte::CsvTable& table,
                   const cocotte::Dataset& dataset) {
    dataset.validate();
    FUZZ_CHECK(dataset.size() == table.rows.size());
    FUZZ_CHECK(dataset.input_names == structure.input_names());
    FUZZ_CHECK(dataset.output_names == structure.output_names());
    FUZZ_CHECK(dataset.groups.size() == structure.groups.size());
    const Eigen::MatrixXd inputs = cocotte::select_columns(table, dataset.input_names);
    FUZZ_CHECK(inputs == dataset.inputs);
    const cocotte::Dataset first = dataset.head(dataset.size() / 2);
    first.validate();
    FUZZ_CHECK(first.size() == dataset.size() / 2);
    std::vector<cocotte::PointIndex> reversed;
    for (std::size_t i = dataset.size(); i-- > 0;) {
        reversed.push_back(static_cast<cocotte::PointIndex>(i));
    }
    const cocotte::Dataset backwards = dataset.subset(reversed);
    backwards.validate();
    FUZZ_CHECK(backwards.inputs.colwise().reverse() == dataset.inputs);
    FUZZ_CHECK(backwards.precisions.colwise().reverse() == dataset.precisions);
}

// Single linkage to the end over every group, both metrics: every pair is offered and merged.
void check_linkage(const cocotte::Dataset& dataset) {
    constexpr std::size_t kMaxLinkedPoints = 64;  // n^2 per merge: keep each input fast
    if (dataset.size() > kMaxLinkedPoints) return;
    for (const cocotte::OutputGroup& group : dataset.groups) {
        for (const cocotte::Metric metric :
             {cocotte::Metric::manhattan, cocotte::Metric::euclidean}) {
            const cocotte::PointDistance distance(dataset, group,
                                                  cocotte::DistanceOptions{metric, true});
            cocotte::DenseLinkageQueue queue(distance);
            auto next_id = static_cast<cocotte::SetId>(dataset.size());
            while (const auto candidate = queue.next()) {
                FUZZ_CHECK(candidate->distance >= 0.0 &&
                           candidate->distance <= std::numeric_limits<float>::max());
                queue.merged(candidate->a, candidate->b, next_id++);
            }
            FUZZ_CHECK(queue.live_sets() == (dataset.size() > 0 ? 1u : 0u));
        }
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const void* nul = std::memchr(data, '\0', size);
    if (nul == nullptr) return 0;
    const auto split = static_cast<std::size_t>(static_cast<const std::uint8_t*>(nul) - data);
    const std::string structure_text = cocotte::fuzz::as_text(data, split);
    const std::string csv_text = cocotte::fuzz::as_text(data + split + 1, size - split - 1);
    try {
        const cocotte::Structure structure =
            cocotte::parse_structure(structure_text, "fuzz.structure");
        const cocotte::CsvTable table = cocotte::parse_csv(csv_text, "fuzz.csv");
        const cocotte::Dataset dataset = cocotte::make_dataset(structure, table);
        check_dataset(structure, table, dataset);
        check_linkage(dataset);
    } catch (const cocotte::InputError& error) {
        FUZZ_CHECK(error.file() == "fuzz.structure" || error.file() == "fuzz.csv");
    }
    return 0;
}
