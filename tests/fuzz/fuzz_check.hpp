// Shared by the fuzz targets: a property check that crashes loudly, so libFuzzer keeps the input.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace cocotte::fuzz {

// A violated property is a finding like a crash: print it and abort.
[[noreturn]] inline void property_failed(const char* what, const char* file, int line) {
    std::fprintf(stderr, "%s:%d: fuzz property violated: %s\n", file, line, what);
    std::abort();
}

inline std::string as_text(const std::uint8_t* data, std::size_t size) {
    return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace cocotte::fuzz

#define FUZZ_CHECK(condition) \
    ((condition) ? (void)0 : ::cocotte::fuzz::property_failed(#condition, __FILE__, __LINE__))
