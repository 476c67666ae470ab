#include "frame_size.hpp"

#include <charconv>
#include <stdexcept>

namespace cocotte::render {

void parse_frame_size(std::string_view option, const std::string& text, int& width, int& height) {
    const std::size_t x = text.find('x');
    const auto fail = [&] {
        throw std::invalid_argument(std::string(option) +
                                    " must be WIDTHxHEIGHT with each from 64 to 8192, e.g. "
                                    "1280x720, got '" +
                                    text + "'");
    };
    if (x == std::string::npos) fail();
    const auto part = [&](const std::string& digits) {
        int value = 0;
        const auto [stop, error] =
            std::from_chars(digits.data(), digits.data() + digits.size(), value);
        if (digits.empty() || error != std::errc() || stop != digits.data() + digits.size() ||
            value < 64 || value > 8192)
            fail();
        return value;
    };
    width = part(text.substr(0, x));
    height = part(text.substr(x + 1));
}

CLI::Validator frame_size_validator() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            int width = 0, height = 0;
            try {
                parse_frame_size("the size", text, width, height);
            } catch (const std::invalid_argument& error) {
                return error.what();
            }
            return std::string();
        },
        "WIDTHxHEIGHT");
}

}  // namespace cocotte::render
