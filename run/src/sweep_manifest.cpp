// A sweep folder's sweep.txt, read by the jobs a sweep emits (`sweep-run`) and by `--collect`.
// Only core's error type: the fuzz target builds this file alone.
#include <array>
#include <cocotte/errors.hpp>
#include <cocotte/run/sweep.hpp>
#include <string>

namespace cocotte::run {
namespace {

constexpr const char* kFirstLine = "cocotte-sweep 1";

// The options given once, with where each is kept.
std::array<std::pair<const char*, std::string SweepManifest::*>, 7> single_options() {
    return {{{"--data", &SweepManifest::data},
             {"--structure", &SweepManifest::structure},
             {"--test", &SweepManifest::test},
             {"--test-structure", &SweepManifest::test_structure},
             {"--points", &SweepManifest::points},
             {"--repeats", &SweepManifest::repeats},
             {"--seed", &SweepManifest::seed}}};
}

}  // namespace

std::string format_sweep_manifest(const SweepManifest& manifest) {
    std::string text = std::string(kFirstLine) + "\n";
    for (const auto& [name, member] : single_options()) {
        text += std::string(name) + " " + manifest.*member + "\n";
    }
    for (const std::string& variant : manifest.variants) text += "--variant " + variant + "\n";
    for (const std::string& baseline : manifest.baselines) text += "--baseline " + baseline + "\n";
    return text;
}

SweepManifest parse_sweep_manifest(const std::string& text, const std::string& file_name) {
    SweepManifest manifest;
    const auto options = single_options();
    std::array<bool, options.size()> seen{};
    std::size_t line_number = 0;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        std::string line = text.substr(start, end - start);
        start = end + 1;
        ++line_number;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        // A value with a line break or another control character would not read back the same
        // once written (the one '\r' before a line's end is a CRLF file's and is dropped).
        for (const char c : line) {
            const auto byte = static_cast<unsigned char>(c);
            if ((byte < 0x20 && c != '\t') || byte == 0x7F) {
                const std::string name = line.substr(0, line.find(' '));
                throw InputError(file_name, line_number, name.empty() ? "option" : name,
                                 "holds a control character (byte " + std::to_string(byte) + ")");
            }
        }
        if (line_number == 1) {
            if (line != kFirstLine) {
                throw InputError(file_name, 1, "format",
                                 "not a cocotte sweep's options file (expected '" +
                                     std::string(kFirstLine) + "' on its first line)");
            }
            continue;
        }
        const std::size_t space = line.find(' ');
        const std::string name = line.substr(0, space);
        const std::string value = space == std::string::npos ? "" : line.substr(space + 1);
        if (name.empty()) throw InputError(file_name, line_number, "option", "the line is empty");
        if (value.empty()) {
            throw InputError(file_name, line_number, name, "has no value");
        }
        if (name == "--variant") {
            manifest.variants.push_back(value);
        } else if (name == "--baseline") {
            manifest.baselines.push_back(value);
        } else {
            std::size_t k = 0;
            while (k < options.size() && name != options[k].first) ++k;
            if (k == options.size()) {
                throw InputError(file_name, line_number, name, "is not a sweep option");
            }
            if (seen[k]) throw InputError(file_name, line_number, name, "is given twice");
            seen[k] = true;
            manifest.*options[k].second = value;
        }
    }
    if (line_number == 0) {
        throw InputError(file_name, 1, "format", "the file is empty: not a sweep's options file");
    }
    for (std::size_t k = 0; k < options.size(); ++k) {
        if (!seen[k]) throw InputError(file_name, 0, options[k].first, "is missing");
    }
    return manifest;
}

}  // namespace cocotte::run
