// Every input the fuzzer once broke (tests/data/fuzz_regressions/), and the seed corpus, through the
// fuzzed pipeline with glslang always on: no crash, no broken property, and a refusal says why.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/fuzz/fuzz_pipeline.h"
#include "tests/support/test_paths.h"

namespace {

namespace fs = std::filesystem;

std::string readBytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::vector<fs::path> filesIn(const fs::path& dir) {
    std::vector<fs::path> out;
    if (fs::is_directory(dir))
        for (const auto& e : fs::directory_iterator(dir))
            if (e.is_regular_file() && e.path().filename().string()[0] != '.' && e.path().extension() != ".md")
                out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

void expectHandled(const fs::path& file) {
    SCOPED_TRACE(file.string());
    const fuzzing::Outcome out = fuzzing::runPipeline(readBytes(file), fuzzing::Glslang::Always);
    for (const auto& v : out.violations) ADD_FAILURE() << v;
    if (!out.generated) {
        EXPECT_TRUE(graph::hasErrors(out.diagnostics)) << "refused without an error diagnostic";
        for (const auto& d : out.diagnostics) EXPECT_FALSE(d.message.empty());
    }
}

TEST(FuzzRegressions, EveryReproducerIsHandled) {
    const auto files = filesIn(testing_support::sourceDir() / "tests/data/fuzz_regressions");
    for (const auto& f : files) expectHandled(f);
    std::cout << files.size() << " reproducers\n";
}

TEST(FuzzRegressions, SeedCorpusIsHandled) {
    for (const auto& f : filesIn(testing_support::sourceDir() / "tests/data/bad")) expectHandled(f);
    for (const auto& f : filesIn(testing_support::examplesDir()))
        if (f.extension() == ".json") {
            expectHandled(f);
            EXPECT_TRUE(fuzzing::runPipeline(readBytes(f), fuzzing::Glslang::Never).generated) << f;
        }
}

// The first finding: 1e39 became "inf.0" in the shader. A constant a 32-bit float cannot hold is an error.
TEST(FuzzRegressions, ConstantBeyondFloatRangeIsAValidationError) {
    const auto file = testing_support::sourceDir() / "tests/data/fuzz_regressions/constant_beyond_float_range.json";
    const fuzzing::Outcome out = fuzzing::runPipeline(readBytes(file), fuzzing::Glslang::Always);
    ASSERT_FALSE(out.generated);
    ASSERT_FALSE(out.diagnostics.empty());
    EXPECT_EQ(out.diagnostics[0].node, "c");
    EXPECT_EQ(out.diagnostics[0].field, "value");
    EXPECT_NE(out.diagnostics[0].message.find("32-bit float"), std::string::npos) << out.diagnostics[0].message;
}

}  // namespace
