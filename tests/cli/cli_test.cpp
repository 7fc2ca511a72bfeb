// The command line as a user runs it: exit codes and messages.
#include <array>
#include <cstdio>
#include <memory>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/test_paths.h"

namespace {

struct CliRun {
    int code;
    std::string output;  // stdout and stderr
};

CliRun run(const std::string& args) {
    const std::string command = std::string(SHADEGRAPH_CLI) + " " + args + " 2>&1";
    CliRun r{0, ""};
    FILE* pipe = ::popen(command.c_str(), "r");
    std::array<char, 4096> buf{};
    size_t n;
    while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
    const int status = ::pclose(pipe);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

std::string example(const std::string& name) { return (testing_support::examplesDir() / name).string(); }
std::string bad(const std::string& name) { return (testing_support::sourceDir() / "tests/data/bad" / name).string(); }

TEST(Cli, CompilePrintsGlsl) {
    CliRun r = run("compile " + example("blinn_phong_sphere.json"));
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_EQ(r.output.rfind("#version 330 core", 0), 0u);
    EXPECT_NE(r.output.find("void main()"), std::string::npos);
}

TEST(Cli, CompileWritesAFile) {
    const auto out = std::filesystem::temp_directory_path() / "sg_cli_test.frag";
    CliRun r = run("compile " + example("blinn_phong_sphere.json") + " -o " + out.string());
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_TRUE(std::filesystem::file_size(out) > 100);
    std::filesystem::remove(out);
}

TEST(Cli, CompileCutAtNode) {
    CliRun r = run("compile " + example("blinn_phong_sphere.json") + " --node kd");
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("sg_emit(vec4(n_kd_color, 1.0));"), std::string::npos);
}

TEST(Cli, ValidateGoodAndBad) {
    EXPECT_EQ(run("validate " + example("blinn_phong_sphere.json")).code, 0);
    CliRun r = run("validate " + bad("type_mismatch.json") + " " + bad("unknown_input.json"));
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.output.find("node \"shade\" (blinn_phong): input \"shininess\" expects float"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("unknown input \"kdd\""), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("type_mismatch.json:"), std::string::npos) << "messages name the file";
    CliRun m = run("validate " + bad("malformed.json"));
    EXPECT_EQ(m.code, 1);
    EXPECT_NE(m.output.find("malformed.json:5:"), std::string::npos) << m.output;
}

TEST(Cli, MissingFileIsInvalidInput) {
    CliRun r = run("validate /no/such/graph.json");
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.output.find("/no/such/graph.json"), std::string::npos);
}

TEST(Cli, UsageErrorsExit2) {
    EXPECT_EQ(run("").code, 2);
    EXPECT_EQ(run("frobnicate").code, 2);
    EXPECT_EQ(run("compile").code, 2);
    EXPECT_EQ(run("--help").code, 0);
}

TEST(Cli, NodesJsonIsCompleteAndMachineReadable) {
    CliRun r = run("nodes --json");
    ASSERT_EQ(r.code, 0);
    auto j = nlohmann::json::parse(r.output);
    ASSERT_TRUE(j["nodes"].is_array());
    bool sawTexture = false;
    for (const auto& n : j["nodes"]) {
        EXPECT_TRUE(n.contains("doc"));
        EXPECT_TRUE(n.contains("inputs"));
        if (n["name"] == "texture") {
            sawTexture = true;
            EXPECT_EQ(n["outputs"].size(), 3u);
            EXPECT_EQ(n["settings"][2]["name"], "min_filter");
        }
    }
    EXPECT_TRUE(sawTexture);
    CliRun text = run("nodes");
    EXPECT_EQ(text.code, 0);
    EXPECT_NE(text.output.find("blinn_phong - "), std::string::npos);
}

TEST(Cli, FormatCheck) {
    EXPECT_EQ(run("format --check " + example("blinn_phong_sphere.json")).code, 0);
}

}  // namespace
