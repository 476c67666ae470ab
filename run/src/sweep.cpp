// The subset rule of a sweep's runs and the baselines' names.
#include <cocotte/run/sweep.hpp>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

namespace cocotte::run {
namespace {

// SplitMix64's finaliser (Steele, Lea, Flood 2014): every input bit moves every output bit.
std::uint64_t mix(std::uint64_t value) {
    value += 0x9e3779b97f4a7c15ULL;
    value = (value ^ (value >> 30)) * 0xbf58476d1ce4e5b9ULL;
    value = (value ^ (value >> 27)) * 0x94d049bb133111ebULL;
    return value ^ (value >> 31);
}

}  // namespace

std::uint64_t subset_seed(std::uint64_t seed, std::size_t n, std::size_t repeat) {
    return mix(mix(mix(seed) ^ static_cast<std::uint64_t>(n)) ^ static_cast<std::uint64_t>(repeat));
}

std::vector<PointIndex> subset_rows(std::uint64_t subset_seed, std::size_t n, std::size_t total) {
    if (n > total) {
        throw std::invalid_argument("a subset of " + std::to_string(n) + " rows out of " +
                                    std::to_string(total));
    }
    std::vector<PointIndex> rows(total);
    std::iota(rows.begin(), rows.end(), PointIndex{0});
    std::mt19937_64 generator(subset_seed);
    // Partial Fisher-Yates: position i takes a row drawn uniformly from positions i..total-1.
    // The draw is by hand, not std::uniform_int_distribution, whose algorithm the standard
    // leaves to the library: the same rows on every standard library.
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint64_t span = total - i;
        // Rejection keeps the draw uniform: values past the last whole multiple of span go.
        const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() -
                                    std::numeric_limits<std::uint64_t>::max() % span;
        std::uint64_t draw = generator();
        while (draw >= limit) draw = generator();
        std::swap(rows[i], rows[i + static_cast<std::size_t>(draw % span)]);
    }
    rows.resize(n);
    std::sort(rows.begin(), rows.end());
    return rows;
}

std::vector<std::string> baseline_names() {
    return {"nearest-neighbour", "global-polynomial", "forest-regression"};
}

std::string to_string(Baseline baseline) {
    return baseline_names()[static_cast<std::size_t>(baseline)];
}

std::optional<Baseline> parse_baseline(const std::string& name) {
    const std::vector<std::string> names = baseline_names();
    const auto found = std::find(names.begin(), names.end(), name);
    if (found == names.end()) return std::nullopt;
    return static_cast<Baseline>(found - names.begin());
}

}  // namespace cocotte::run
