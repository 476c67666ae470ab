// How large a frame's text is: the UI scale a render size gets (views::default_ui_scale), the
// caption's font size it gives, the layouts built with that font and `cocotte render --scale`.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <cocotte/views/fonts.hpp>
#include <cocotte/views/theme.hpp>
#include <cocotte/views/views.hpp>

#include "../headless/cli_runner.hpp"
#include "../support/imgui_frame.hpp"

namespace cocotte::testing {
namespace {

// The caption as every frame drew it before --scale: the 15 px theme font at the titles' 1.25.
constexpr float kCaptionAtScaleOne = 18.75f;

TEST(RenderTextScale, FramesUpTo1280x720KeepScaleOneAndLargerOnesGrow) {
    for (const auto& [width, height] :
         {std::pair{1280, 720}, std::pair{900, 560}, std::pair{640, 400}, std::pair{64, 64},
          std::pair{1920, 700}, std::pair{1000, 2000}}) {
        EXPECT_EQ(views::default_ui_scale(width, height), 1.0f) << width << "x" << height;
    }
    EXPECT_EQ(views::default_ui_scale(1920, 1080), 1.5f);
    EXPECT_EQ(views::default_ui_scale(2560, 1440), 2.0f);
    EXPECT_EQ(views::default_ui_scale(3840, 2160), 3.0f);
    EXPECT_EQ(views::default_ui_scale(1600, 1000), 1.25f) << "the quarter below 1.25 x 1.39";
    EXPECT_EQ(views::default_ui_scale(8192, 8192), views::kMaxUiScale);
}

TEST(RenderTextScale, TheCaptionIsAtLeast28PixelsAt1920x1080AndAsBeforeAt1280x720) {
    EXPECT_GE(views::caption_font_size(views::default_ui_scale(1920, 1080)), 28.0f);
    EXPECT_EQ(views::caption_font_size(views::default_ui_scale(1280, 720)), kCaptionAtScaleOne);
    EXPECT_EQ(views::caption_font_size(2.0f), 2.0f * kCaptionAtScaleOne);
    // Never smaller than the panel titles.
    EXPECT_GE(views::theme().caption_scale, views::theme().title_scale);
}

// The layout measures the caption with the ImGui font it is drawn with: built at the scale, it
// agrees with the rule, and the strip grows with it.
TEST(RenderTextScale, TheLayoutsCaptionFollowsTheFontAtlasScale) {
    const views::Rect full_hd{ImVec2(0, 0), ImVec2(1920, 1080)};
    float strip_at_one = 0.0f;
    for (const float scale : {1.0f, views::default_ui_scale(1920, 1080), 2.0f}) {
        test_support::ImGuiFrame frame(ImVec2(1920, 1080), scale);
        ASSERT_TRUE(frame.theme_font_loaded());
        for (const auto& name : views::layout_names()) {
            const views::Layout layout = views::compute_layout(name, full_hd);
            EXPECT_FLOAT_EQ(layout.caption_font_size, views::caption_font_size(scale))
                << name << " at " << scale;
            ASSERT_TRUE(layout.explanation.has_value());
            EXPECT_GT(layout.explanation->height(), layout.caption_font_size) << name;
        }
        const float strip = views::compute_layout("studio", full_hd).explanation->height();
        if (scale == 1.0f) strip_at_one = strip;
        if (scale > 1.0f) {
            EXPECT_GT(strip, strip_at_one) << scale;
        }
    }
}

// `cocotte render` prints the caption size its own first frame's layout measured.
float rendered_caption_size(const CliResult& result) {
    const std::string marker = "caption font ";
    const std::size_t at = result.err.find(marker);
    if (at == std::string::npos) return 0.0f;
    return std::stof(result.err.substr(at + marker.size()));
}

TEST(RenderTextScale, RenderDrawsTheCaptionAtTheRulesSize) {
    ScratchDir scratch("render-text-scale");
    const std::string base = "render --scene step --points 20 --seed 1 --every 1000000 --captions ";
    const auto render = [&](const std::string& extra, const std::string& folder) {
        const CliResult r = run_cli(base + extra + " --out " + quote(scratch / folder), scratch);
        EXPECT_EQ(r.exit_code, 0) << r.err;
        return r;
    };
    const CliResult full_hd = render("--size 1920x1080", "full-hd");
    EXPECT_NE(full_hd.err.find("UI scale 1.5,"), std::string::npos) << full_hd.err;
    EXPECT_GE(rendered_caption_size(full_hd), 28.0f) << full_hd.err;
    const CliResult hd = render("--size 1280x720", "hd");
    EXPECT_EQ(rendered_caption_size(hd), kCaptionAtScaleOne) << hd.err;
    const CliResult doubled = render("--size 640x400 --scale 2", "doubled");
    EXPECT_EQ(rendered_caption_size(doubled), 2.0f * kCaptionAtScaleOne) << doubled.err;
    const CliResult asked = render("--size 1920x1080 --scale 1", "asked");
    EXPECT_EQ(rendered_caption_size(asked), kCaptionAtScaleOne) << "--scale wins: " << asked.err;
    // And the pixels: a larger caption is another picture.
    EXPECT_NE(read_text(frames_in(scratch / "full-hd").front()),
              read_text(frames_in(scratch / "asked").front()));
}

TEST(RenderTextScale, BadScaleIsBadUsageNamingTheOption) {
    ScratchDir scratch("render-bad-scale");
    for (const char* scale : {"0", "0.25", "5", "-1", "big", "nan"}) {
        const CliResult r = run_cli(std::string("render --scene step --points 10 --scale ") +
                                        quote(scale) + " --out " + quote(scratch / "out"),
                                    scratch);
        EXPECT_EQ(r.exit_code, 2) << scale << ": " << r.err;
        EXPECT_NE(r.err.find("cocotte render: error: "), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("--scale"), std::string::npos) << r.err;
        EXPECT_FALSE(std::filesystem::exists(scratch / "out")) << "bad usage writes nothing";
    }
}

}  // namespace
}  // namespace cocotte::testing
