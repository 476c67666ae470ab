// The learning curves as a PNG, through the same renderer and encoder as `cocotte render`.
#include "curves_picture.hpp"

#include <stdexcept>

#include <cocotte/io.hpp>
#include <cocotte/views/fonts.hpp>

#include "frame_renderer.hpp"

namespace cocotte::render {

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

void write_curves_png(const std::filesystem::path& file, const views::CurvesData& data,
                      const std::string& size) {
    int width = 0, height = 0;
    parse_frame_size("the curves' size", size, width, height);
    const std::string fonts_dir = views::find_theme_fonts_dir(views::theme_font_dirs()).string();
    FrameRenderer renderer(width, height, fonts_dir, views::default_ui_scale(width, height));
    Image image;
    const views::Rect whole{ImVec2(0, 0),
                            ImVec2(static_cast<float>(width), static_cast<float>(height))};
    renderer.render([&](ImDrawList* draw) { views::draw_learning_curves(draw, data, whole); },
                    image);
    PngEncoder encoder;
    write_file_atomically(file, encoder.encode(image));
}

}  // namespace cocotte::render
