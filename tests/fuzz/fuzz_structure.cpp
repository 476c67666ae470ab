// libFuzzer target: cocotte::parse_structure on arbitrary bytes.
// Bad input must end in InputError only; a structure that is read must obey its own rules.
#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <variant>

#include <cocotte/io.hpp>

#include "fuzz_check.hpp"

namespace {

void check_structure(const cocotte::Structure& structure) {
    FUZZ_CHECK(structure.file == "fuzz.structure");
    FUZZ_CHECK(!structure.declarations.empty());
    FUZZ_CHECK(!structure.groups.empty());
    std::set<std::string> declared;
    for (const auto& declaration : structure.declarations) {
        FUZZ_CHECK(!declaration.name.empty());
        FUZZ_CHECK(declaration.line >= 1);
        FUZZ_CHECK(declared.insert(declaration.name).second);
        if (const double* precision = std::get_if<double>(&declaration.precision)) {
            FUZZ_CHECK(std::isfinite(*precision) && *precision > 0.0);
        }
        if (const std::string* column = std::get_if<std::string>(&declaration.precision)) {
            FUZZ_CHECK(!column->empty());
            FUZZ_CHECK(*column != declaration.name);  // no value is its own precision
        }
    }
    std::set<std::string> outputs;
    for (const auto& group : structure.groups) {
        FUZZ_CHECK(!group.empty());
        for (const std::string& name : group) {
            FUZZ_CHECK(declared.contains(name));
            FUZZ_CHECK(outputs.insert(name).second);
        }
    }
    const std::vector<std::string> inputs = structure.input_names();
    FUZZ_CHECK(!inputs.empty());
    FUZZ_CHECK(inputs.size() + outputs.size() == declared.size());
    FUZZ_CHECK(structure.output_names().size() == outputs.size());
    for (const std::string& input : inputs) FUZZ_CHECK(!outputs.contains(input));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text = cocotte::fuzz::as_text(data, size);
    cocotte::Structure structure;
    try {
        structure = cocotte::parse_structure(text, "fuzz.structure");
    } catch (const cocotte::InputError& error) {
        FUZZ_CHECK(error.file() == "fuzz.structure");
        return 0;
    }
    check_structure(structure);
    return 0;
}
