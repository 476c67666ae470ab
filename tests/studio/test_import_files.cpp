// Opening a dataset from files: what a drop names, a bad drop that keeps the session, the arm
// data dropped with and without its structure file, and the panel's file browser.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "../support/datasets.hpp"
#include "../support/scratch.hpp"
#include "file_browser.hpp"
#include "import_files.hpp"
#include "session.hpp"

namespace cocotte::studio {
namespace {

namespace fs = std::filesystem;

void finish_job(Session& session) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(300);
    while (session.job() != nullptr && std::chrono::steady_clock::now() < deadline) {
        session.poll();
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ASSERT_EQ(session.job(), nullptr) << "the job did not finish";
}

class DropTest : public ::testing::Test {
  protected:
    test_support::ScratchDir scratch_;
    fs::path folder_ = scratch_.path();
    StudioSettings settings_;
    Session session_{settings_};
};

TEST_F(DropTest, ACsvTakesTheDroppedStructureOrTheOneBesideIt) {
    const fs::path csv = scratch_.write("data/points.CSV", "x,y\n");
    const fs::path structure = scratch_.write("elsewhere/s.txt", "x\ny 0.1\n\ny\n");
    DroppedDataset both = dataset_of_drop({structure.string(), csv.string()});
    EXPECT_EQ(both.problem, "");
    EXPECT_EQ(both.csv, csv.string());
    EXPECT_EQ(both.structure, structure.string());

    const DroppedDataset alone = dataset_of_drop({csv.string()});
    EXPECT_EQ(alone.csv, "");
    EXPECT_NE(alone.problem.find("structure.txt"), std::string::npos) << alone.problem;
    const fs::path beside = scratch_.write("data/structure.txt", "x\ny 0.1\n\ny\n");
    const DroppedDataset found = dataset_of_drop({csv.string()});
    EXPECT_EQ(found.problem, "");
    EXPECT_EQ(found.structure, beside.string());

    EXPECT_NE(dataset_of_drop({structure.string()}).problem.find("Drop a .csv"), std::string::npos);
    EXPECT_NE(dataset_of_drop({csv.string(), csv.string()}).problem.find("one .csv"),
              std::string::npos);
    EXPECT_NE(dataset_of_drop({csv.string(), structure.string(), beside.string()})
                  .problem.find("at most one structure"),
              std::string::npos);
}

TEST_F(DropTest, ABadDropIsAMessageAndTheSessionStays) {
    ASSERT_TRUE(session_.open_scene("step"));
    session_.set_parameter("points", 20);
    session_.learn();
    finish_job(session_);
    ASSERT_NE(session_.shown(), nullptr);
    const std::string csv_before = settings_.import_csv;
    // A binary file named .csv, with a structure file beside it.
    {
        std::ofstream out(folder_ / "binary.csv", std::ios::binary);
        for (int i = 0; i < 512; ++i) out.put(static_cast<char>((i * 37) % 256));
    }
    scratch_.write("structure.txt", "x\ny 0.1\n\ny\n");
    EXPECT_FALSE(open_dropped_files(session_, {(folder_ / "binary.csv").string()}));
    EXPECT_NE(session_.error.find("Cannot import the dataset"), std::string::npos)
        << session_.error;
    EXPECT_NE(session_.error.find("binary.csv"), std::string::npos) << session_.error;
    EXPECT_EQ(session_.job(), nullptr) << "nothing to learn";
    EXPECT_EQ(session_.source_name(), "step");
    EXPECT_FALSE(session_.imported());
    EXPECT_EQ(settings_.import_csv, csv_before) << "the next import's files are not the bad ones";
    EXPECT_EQ(session_.shown()->run.data.size(), 20u);

    session_.error.clear();
    EXPECT_FALSE(open_dropped_files(session_, {(folder_ / "structure.txt").string()}));
    EXPECT_NE(session_.error.find("Drop a .csv"), std::string::npos) << session_.error;
    EXPECT_EQ(session_.source_name(), "step");
}

TEST_F(DropTest, TheArmDataDroppedWithItsStructureIsImportedAndLearned) {
    COCOTTE_SKIP_WITHOUT_ARM_DATA();
    ASSERT_TRUE(open_dropped_files(session_, {test_support::arm_file("training.csv")}))
        << session_.error << " (structure.txt lies beside training.csv)";
    EXPECT_TRUE(session_.imported());
    EXPECT_EQ(session_.source_name(), "training.csv");
    const Session::ImportedFiles& files = session_.imported_files();
    EXPECT_EQ(files.rows, 300u);
    EXPECT_EQ(files.outputs, 3u);
    EXPECT_EQ(fs::path(files.structure).filename(), "structure.txt");
    ASSERT_NE(session_.job(), nullptr) << "a drop learns at once";
    session_.cancel_learning();
    finish_job(session_);
}

TEST_F(DropTest, TheBrowserListsFoldersFirstAndMovesUpAndDown) {
    scratch_.write("b.csv", "");
    scratch_.write("a.txt", "");
    scratch_.write("sub/inner.csv", "");
    fs::create_directories(folder_ / "another");
    FileBrowser browser(folder_);
    EXPECT_EQ(browser.error(), "");
    EXPECT_EQ(browser.folder(), fs::absolute(folder_).lexically_normal());
    std::vector<std::string> names;
    for (const auto& entry : browser.entries())
        names.push_back(entry.name + (entry.folder ? "/" : ""));
    EXPECT_EQ(names, (std::vector<std::string>{"another/", "sub/", "a.txt", "b.csv"}));
    browser.enter("sub");
    ASSERT_EQ(browser.entries().size(), 1u);
    EXPECT_EQ(browser.entries().front().name, "inner.csv");
    browser.up();
    EXPECT_EQ(browser.folder(), fs::absolute(folder_).lexically_normal());
    EXPECT_EQ(browser.entries().size(), 4u);
}

TEST_F(DropTest, AFolderThatIsGoneIsAMessageAndTheListingStays) {
    FileBrowser browser(folder_);
    scratch_.write("kept.csv", "");
    browser.refresh();
    ASSERT_EQ(browser.entries().size(), 1u);
    browser.enter("no-such-folder");
    EXPECT_NE(browser.error().find("Cannot list"), std::string::npos) << browser.error();
    EXPECT_NE(browser.error().find("no-such-folder"), std::string::npos) << browser.error();
    EXPECT_EQ(browser.folder(), fs::absolute(folder_).lexically_normal());
    EXPECT_EQ(browser.entries().size(), 1u);
}

TEST_F(DropTest, AFolderWithoutPermissionIsAMessage) {
    // Root reads every folder: the permission case needs an ordinary user.
    if (geteuid() == 0) GTEST_SKIP() << "running as root: a folder without permission is listed";
    scratch_.write("kept.csv", "");
    fs::create_directories(folder_ / "locked");
    FileBrowser browser(folder_);
    fs::permissions(folder_ / "locked", fs::perms::none);
    browser.enter("locked");
    fs::permissions(folder_ / "locked", fs::perms::owner_all);
    EXPECT_NE(browser.error().find("locked"), std::string::npos) << browser.error();
    EXPECT_EQ(browser.entries().size(), 2u) << "kept.csv and locked/";
}

}  // namespace
}  // namespace cocotte::studio
