// The editor's preferences file: read back as written, folders made absolute and kept once, and a
// broken file read as the defaults with a note, never a crash.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "editor/preferences.h"

namespace {

namespace fs = std::filesystem;

class PreferencesFile : public ::testing::Test {
protected:
    void SetUp() override {
        m_dir = fs::temp_directory_path() / ("sg_preferences_" + std::to_string(::getpid()));
        fs::remove_all(m_dir);
    }
    void TearDown() override { fs::remove_all(m_dir); }
    fs::path m_dir;
};

TEST_F(PreferencesFile, LibraryFoldersAreKeptAbsoluteOnceAndInOrder) {
    std::string problem;
    editor::Preferences fresh(m_dir / "config", &problem);
    EXPECT_TRUE(fresh.libraryFolders().empty());
    EXPECT_TRUE(problem.empty()) << "no file yet is the defaults, not a problem";
    std::string error;
    ASSERT_TRUE(fresh.setLibraryFolders({"/b/lib", "/a/lib/", "/b/lib", ""}, &error)) << error << " (the config folder is made)";
    EXPECT_EQ(fresh.libraryFolders(), (std::vector<std::string>{"/b/lib", "/a/lib"}));
    EXPECT_EQ(editor::Preferences(m_dir / "config").libraryFolders(), (std::vector<std::string>{"/b/lib", "/a/lib"}));
    ASSERT_TRUE(fresh.setLibraryFolders({"relative"}, &error));
    EXPECT_EQ(editor::Preferences(m_dir / "config").libraryFolders(), std::vector<std::string>{(fs::current_path() / "relative").string()});
}

TEST_F(PreferencesFile, ABrokenFileIsTheDefaultsWithANote) {
    fs::create_directories(m_dir);
    for (const char* text : {"{not json", "[1, 2]", R"({"library_folders": "one"})"}) {
        std::ofstream(m_dir / "preferences.json") << text;
        std::string problem;
        editor::Preferences read(m_dir, &problem);
        EXPECT_TRUE(read.libraryFolders().empty()) << text;
        EXPECT_NE(problem.find("not a preferences file"), std::string::npos) << text;
    }
    std::ofstream(m_dir / "preferences.json") << R"({"library_folders": ["/x", 3, ""], "later": true})";
    EXPECT_EQ(editor::Preferences(m_dir).libraryFolders(), std::vector<std::string>{"/x"}) << "what it can use of it";
}

}  // namespace
