// libFuzzer target: cocotte::trace_from_json on arbitrary bytes.
// Bad input must end in InputError only; a trace that loads must write back to a file that
// loads to the same trace.
#include <cstdint>
#include <string>

#include <cocotte/io.hpp>
#include <cocotte/trace.hpp>

#include "fuzz_check.hpp"

namespace {

void check_trace(const cocotte::Trace& trace) {
    FUZZ_CHECK(trace.points >= 1);
    FUZZ_CHECK(!trace.groups.empty());
    for (const cocotte::TraceStep& step : trace.steps)
        FUZZ_CHECK(step.group() < trace.groups.size());
    const std::string written = cocotte::trace_to_json(trace);
    const cocotte::Trace again = cocotte::trace_from_json(written, "fuzz.rewritten.json");
    FUZZ_CHECK(cocotte::trace_to_json(again) == written);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text = cocotte::fuzz::as_text(data, size);
    cocotte::Trace trace;
    try {
        trace = cocotte::trace_from_json(text, "fuzz.json");
    } catch (const cocotte::InputError& error) {
        FUZZ_CHECK(error.file() == "fuzz.json");
        return 0;
    }
    check_trace(trace);
    return 0;
}
