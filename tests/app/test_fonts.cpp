// Where the studio and `cocotte render` look for the theme font, and the error when it is gone.
#include <gtest/gtest.h>

#include <cocotte/views/fonts.hpp>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "../support/scratch.hpp"

namespace cocotte::views {
namespace {

namespace fs = std::filesystem;

TEST(ThemeFontDirs, BesideTheBinaryFirstThenTheSourceTree) {
    const std::vector<fs::path> dirs = theme_font_dirs();
    ASSERT_EQ(dirs.size(), 2u);
    const fs::path exe_dir = fs::read_symlink("/proc/self/exe").parent_path();
    EXPECT_EQ(dirs[0], (exe_dir / ".." / "share" / "cocotte-studio" / "fonts").lexically_normal());
    EXPECT_EQ(fs::canonical(dirs[1]), fs::canonical(fs::path(COCOTTE_ASSETS_DIR) / "fonts"));
    EXPECT_EQ(find_theme_fonts_dir(dirs), dirs[1]) << "a build tree finds the source's fonts";
}

class FontFolders : public ::testing::Test {
  protected:
    FontFolders() {
        fs::create_directories(root_ / "empty");
        scratch_.write(std::string("with-font/") + kThemeFontFile, "not read here");
    }
    test_support::ScratchDir scratch_;
    fs::path root_ = scratch_.path();
};

TEST_F(FontFolders, TheFirstFolderHoldingTheFontWins) {
    EXPECT_EQ(find_theme_fonts_dir({root_ / "missing", root_ / "empty", root_ / "with-font"}),
              root_ / "with-font");
}

TEST_F(FontFolders, NoFolderWithTheFontIsAnErrorNamingEveryPlaceTried) {
    try {
        find_theme_fonts_dir({root_ / "missing", root_ / "empty"});
        FAIL() << "no folder holds the font";
    } catch (const std::runtime_error& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find(kThemeFontFile), std::string::npos) << message;
        EXPECT_NE(message.find((root_ / "missing").string()), std::string::npos) << message;
        EXPECT_NE(message.find((root_ / "empty").string()), std::string::npos) << message;
    }
}

}  // namespace
}  // namespace cocotte::views
