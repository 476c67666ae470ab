// The message of an InputError: file, line, field and what is wrong, in that order.
#include <cocotte/errors.hpp>

#include <utility>

namespace cocotte {
namespace {

std::string format_message(const std::string& file, std::size_t line, const std::string& field,
                           const std::string& what) {
    // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on
    // `":" + std::to_string(line)` once this is inlined into the constructor.
    std::string message = file;
    if (line > 0) {
        message += ':';
        message += std::to_string(line);
    }
    message += ": ";
    if (!field.empty()) {
        message += field;
        message += ": ";
    }
    message += what;
    return message;
}

}  // namespace

InputError::InputError(std::string file, std::size_t line, std::string field,
                       const std::string& what)
    : std::runtime_error(format_message(file, line, field, what)),
      file_(std::move(file)),
      line_(line),
      field_(std::move(field)) {}

}  // namespace cocotte
