// The learning curves as a PNG, through the same renderer and encoder as `cocotte render`.
#include "curves_picture.hpp"

#include <stdexcept>

#include <cocotte/io.hpp>
#include <cocotte/run/sweep.hpp>
#include <cocotte/views/fonts.hpp>

#include "frame_renderer.hpp"

namespace cocotte::render {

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

namespace {

struct CurvesArguments {
    std::string runs;
    std::string size = kDefaultCurvesSize;
    std::string out;
    std::string x_label;
};

}  // namespace

cli::Command add_curves_command(CLI::App& app) {
    auto arguments = std::make_shared<CurvesArguments>();
    app.add_option("--runs", arguments->runs, "a sweep's runs.csv")->required();
    app.add_option("--size", arguments->size, "size WIDTHxHEIGHT")
        ->capture_default_str()
        ->check(frame_size_validator());
    app.add_option("--out", arguments->out, "the PNG to write")->required();
    app.add_option("--x-label", arguments->x_label, "the x axis' name (default: the views')");
    return [arguments] {
        const run::RunsTable runs =
            run::parse_runs_file(read_text_file(arguments->runs), arguments->runs);
        views::CurvesData data = views::make_curves_data(runs);
        if (!arguments->x_label.empty()) data.x_label = arguments->x_label;
        write_curves_png(arguments->out, data, arguments->size);
        return cli::kExitSuccess;
    };
}

}  // namespace cocotte::render
