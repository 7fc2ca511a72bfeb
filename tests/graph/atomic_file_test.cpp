// Saving files: through symbolic links, keeping the mode, refusing read-only files unless asked,
// and cleaning up the temporaries of writers that were killed.
#include "graph/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

std::string readFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void writePlain(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

fs::perms mode(const fs::path& p) { return fs::status(p).permissions() & fs::perms::all; }

class AtomicFile : public ::testing::Test {
protected:
    void SetUp() override {
        dir = fs::temp_directory_path() / ("sg_atomic_" + std::to_string(::getpid()) + "_" +
                                           ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    size_t entries() const {
        size_t n = 0;
        for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
        return n;
    }
    fs::path dir;
};

// A save through a link used to replace the link with a regular file: the real target never got it.
TEST_F(AtomicFile, WritesThroughSymbolicLinksToTheirTarget) {
    fs::create_directories(dir / "real");
    writePlain(dir / "real" / "g.json", "old");
    fs::create_symlink("real/g.json", dir / "hop");
    fs::create_symlink(dir / "hop", dir / "link.json");  // a chain: absolute, then relative
    std::string error;
    ASSERT_TRUE(graph::writeFileAtomically(dir / "link.json", "new", &error)) << error;
    EXPECT_TRUE(fs::is_symlink(dir / "link.json"));
    EXPECT_TRUE(fs::is_symlink(dir / "hop"));
    EXPECT_EQ(readFile(dir / "real" / "g.json"), "new");
    EXPECT_EQ(graph::writeTarget(dir / "link.json"), dir / "real" / "g.json");
    // A dangling link creates its target, and stays a link.
    fs::create_symlink("later.json", dir / "dangling.json");
    ASSERT_TRUE(graph::writeFileAtomically(dir / "dangling.json", "made", &error)) << error;
    EXPECT_TRUE(fs::is_symlink(dir / "dangling.json"));
    EXPECT_EQ(readFile(dir / "later.json"), "made");
}

TEST_F(AtomicFile, KeepsTheModeOfTheFileItReplaces) {
    const fs::path file = dir / "g.json";
    writePlain(file, "old");
    fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);  // 0640
    std::string error;
    ASSERT_TRUE(graph::writeFileAtomically(file, "new", &error)) << error;
    EXPECT_EQ(readFile(file), "new");
    EXPECT_EQ(mode(file), fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
}

// A 0444 file was overwritten without a word and became 0644 (even for root, who may write it).
TEST_F(AtomicFile, RefusesAReadOnlyFileUnlessAskedAndKeepsItReadOnly) {
    const fs::path file = dir / "g.json";
    writePlain(file, "old");
    const fs::perms readOnly = fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read;
    fs::permissions(file, readOnly);
    EXPECT_TRUE(graph::isReadOnlyFile(file));
    std::string error;
    EXPECT_FALSE(graph::writeFileAtomically(file, "new", &error));
    EXPECT_NE(error.find("read-only"), std::string::npos) << error;
    EXPECT_NE(error.find(file.string()), std::string::npos) << error;
    EXPECT_EQ(readFile(file), "old");
    EXPECT_EQ(entries(), 1u) << "no temporary left behind";
    ASSERT_TRUE(graph::writeFileAtomically(file, "new", &error, {true})) << error;
    EXPECT_EQ(readFile(file), "new");
    EXPECT_EQ(mode(file), readOnly);
    EXPECT_FALSE(graph::isReadOnlyFile(dir / "missing.json"));
}

// Killed saves left `*.tmp-PID` files that nothing removed.
TEST_F(AtomicFile, RemovesTemporariesOfWritersThatNoLongerRun) {
    const fs::path file = dir / "g.json";
    writePlain(file, "old");
    // A process id above any pid_max runs nowhere; our parent runs for sure.
    writePlain(dir / "g.json.tmp-999999999", std::string(1 << 20, 'x'));
    const fs::path live = dir / ("g.json.tmp-" + std::to_string(::getppid()));
    writePlain(live, "someone else's save in progress");
    writePlain(dir / "g.json.tmp-notapid", "not ours");
    writePlain(dir / "other.json.tmp-999999999", "another file's");
    std::string error;
    ASSERT_TRUE(graph::writeFileAtomically(file, "new", &error)) << error;
    EXPECT_FALSE(fs::exists(dir / "g.json.tmp-999999999"));
    EXPECT_TRUE(fs::exists(live));
    EXPECT_TRUE(fs::exists(dir / "g.json.tmp-notapid"));
    EXPECT_TRUE(fs::exists(dir / "other.json.tmp-999999999")) << "only the target's own temporaries go";
}

TEST_F(AtomicFile, AFailedWriteSaysWhyAndKeepsTheOldFile) {
    std::string error;
    EXPECT_FALSE(graph::writeFileAtomically(dir / "missing" / "g.json", "x", &error));
    EXPECT_NE(error.find("No such file or directory"), std::string::npos) << error;
    fs::create_directories(dir / "folder.json");
    EXPECT_FALSE(graph::writeFileAtomically(dir / "folder.json", "x", &error));
    EXPECT_NE(error.find("not a regular file"), std::string::npos) << error;
    EXPECT_TRUE(fs::is_directory(dir / "folder.json"));
}

// A write that fails half-way (a full disk; here a file size limit, which fails the same way
// after the first bytes) keeps the old file whole and leaves no temporary behind.
TEST_F(AtomicFile, AWriteThatFailsHalfWayKeepsTheOldFile) {
    const fs::path file = dir / "g.json";
    writePlain(file, "old");
    rlimit saved{};
    ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
    rlimit small = saved;
    small.rlim_cur = 4096;
    void (*previous)(int) = std::signal(SIGXFSZ, SIG_IGN);
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    std::string error;
    const bool written = graph::writeFileAtomically(file, std::string(1 << 16, 'x'), &error);
    ::setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, previous);
    EXPECT_FALSE(written);
    EXPECT_NE(error.find("cannot write"), std::string::npos) << error;
    EXPECT_EQ(readFile(file), "old");
    EXPECT_EQ(entries(), 1u) << "no temporary left behind";
}

}  // namespace
