// libFuzzer target: cocotte::run::parse_sweep_manifest (a sweep folder's sweep.txt, read by
// `sweep-run` and `sweep --collect`) on arbitrary bytes. Bad input must end in InputError naming
// the file and a field; a file that is read must read the same once written again.
#include <cstdint>
#include <string>

#include <cocotte/errors.hpp>
#include <cocotte/run/sweep.hpp>

#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text = cocotte::fuzz::as_text(data, size);
    cocotte::run::SweepManifest manifest;
    try {
        manifest = cocotte::run::parse_sweep_manifest(text, "fuzz.sweep");
    } catch (const cocotte::InputError& error) {
        FUZZ_CHECK(error.file() == "fuzz.sweep");
        FUZZ_CHECK(!error.field().empty());
        return 0;
    }
    FUZZ_CHECK(!manifest.data.empty() && !manifest.points.empty() && !manifest.seed.empty());
    const std::string written = cocotte::run::format_sweep_manifest(manifest);
    const auto again = cocotte::run::parse_sweep_manifest(written, "again.sweep");
    FUZZ_CHECK(cocotte::run::format_sweep_manifest(again) == written);
    FUZZ_CHECK(again.variants == manifest.variants && again.baselines == manifest.baselines);
    return 0;
}
