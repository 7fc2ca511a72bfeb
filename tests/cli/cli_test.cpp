// The command line as a user runs it: exit codes and messages. Tests that render are named
// Cli.Render*: the sanitizer stage runs those without leak checking (Mesa's, scripts/sanitize.sh).
#include <array>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <unistd.h>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "graph/json_io.h"
#include "graph/node_registry.h"
#include "tests/support/lying_png.h"
#include "tests/support/test_paths.h"

namespace {

struct CliRun {
    int code;
    std::string output;  // stdout and stderr
};

CliRun run(const std::string& args) {
    const std::string command = "LIBGL_ALWAYS_SOFTWARE=1 " + std::string(SHADEGRAPH_CLI) + " " + args + " 2>&1";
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

// Each bad case of groups and libraries (issue 11): exit 1, the file, the instance or group, the field.
TEST(Cli, ValidateNamesEachGroupProblemWithItsFileInstanceAndField) {
    struct Case {
        const char* file;
        std::vector<std::string> said;
    };
    const std::vector<Case> cases = {
        {"group_uses_itself.json", {"group \"a\" uses itself: \"a\" -> \"b\" -> \"a\"", "[at /groups/a/nodes]"}},
        {"group_unknown_port.json", {"node \"g\" (grp): unknown input \"b\"", "[at /nodes/0/inputs/b]", "unknown output \"w\" of node \"g\""}},
        {"group_builtin_name.json", {"group \"noise\" has the name of a built-in node type", "[at /groups/noise]"}},
        {"group_type_mismatch.json", {"in group \"grp\" (at \"g\"): node \"o\" (group_output): input \"v\" expects float, got vec3",
                                      "[at /groups/grp/nodes/1/inputs/v/link]"}},
        {"group_no_output.json", {"in group \"grp\" (at \"g\"): the group has no group_output node", "[at /groups/grp/nodes]"}},
        {"group_missing_library.json", {"unknown node type \"studio_marble\"", "library search path: " + example("library"), "[at /nodes/0/type]"}},
    };
    for (const Case& c : cases) {
        CliRun r = run("validate --library " + example("library") + " " + bad(c.file));
        EXPECT_EQ(r.code, 1) << c.file << "\n" << r.output;
        EXPECT_NE(r.output.find(bad(c.file) + ":"), std::string::npos) << "names the file: " << r.output;
        for (const std::string& text : c.said) EXPECT_NE(r.output.find(text), std::string::npos) << c.file << ": " << text << "\n" << r.output;
    }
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

// `format` used to overwrite a 0444 graph (and make it 0644) and to replace a link with a file.
TEST(Cli, FormatLeavesReadOnlyFilesAloneAndWritesThroughLinks) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("sg_cli_format_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::string text;
    {
        std::ifstream in(example("blinn_phong_sphere.json"));
        text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    const std::string untidy = "  " + text;  // valid JSON, not the canonical layout
    { std::ofstream(dir / "locked.json") << untidy; }
    { std::ofstream(dir / "real.json") << untidy; }
    fs::create_symlink("real.json", dir / "link.json");
    fs::permissions(dir / "locked.json", fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);

    CliRun r = run("format " + (dir / "locked.json").string() + " " + (dir / "link.json").string());
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_NE(r.output.find("locked.json: error: the file is read-only"), std::string::npos) << r.output;
    std::ifstream locked(dir / "locked.json");
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(locked), std::istreambuf_iterator<char>()), untidy);
    EXPECT_TRUE(fs::is_symlink(dir / "link.json"));
    std::ifstream real(dir / "real.json");
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(real), std::istreambuf_iterator<char>()), text);
    fs::remove_all(dir);
}

}  // namespace

namespace {

// A texture whose header claims 100000x100000 aborted the whole batch with std::bad_alloc.
TEST(Cli, RenderBatchGoesOnPastATextureClaimingAHugeSize) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("sg_cli_huge_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "out");
    std::ofstream(dir / "huge.png", std::ios::binary) << testing_support::pngClaiming(100000, 100000);
    std::ofstream(dir / "huge.json") << R"({"format": "shadegraph", "version": 1, "nodes": [)"
                                        R"({"id": "tex", "type": "texture", "settings": {"file": "huge.png"}},)"
                                        R"({"id": "out", "type": "output", "inputs": {"color": {"link": "tex.color"}}}]})";
    CliRun r = run("render " + (dir / "huge.json").string() + " " + example("gooch_sphere.json") + " --size 32 -o " +
                   (dir / "out").string());
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_NE(r.output.find("100000x100000"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("1 of 2 graphs failed"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::exists(dir / "out" / "gooch_sphere.png")) << "the rest of the batch must render";
    EXPECT_FALSE(fs::exists(dir / "out" / "huge.png"));
    fs::remove_all(dir);
}

// --samples 64 gave the same bytes as 4 without a word; 3 was taken too.
TEST(Cli, RenderSamplesArePowersOfTwoAndAClampIsStated) {
    namespace fs = std::filesystem;
    const fs::path out = fs::temp_directory_path() / ("sg_cli_samples_" + std::to_string(::getpid()) + ".png");
    CliRun three = run("render " + example("gooch_sphere.json") + " --size 16 --samples 3 -o " + out.string());
    EXPECT_EQ(three.code, 2) << three.output;
    EXPECT_NE(three.output.find("--samples must be a power of two"), std::string::npos) << three.output;
    CliRun many = run("render " + example("gooch_sphere.json") + " --size 16 --samples 64 -o " + out.string());
    EXPECT_EQ(many.code, 0) << many.output;
    EXPECT_NE(many.output.find("warning: --samples 64 is clamped to"), std::string::npos) << many.output;
    fs::remove(out);
}

// Two inputs with one file name silently overwrote each other's image.
TEST(Cli, RenderRefusesTwoGraphsThatWouldWriteOneImage) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("sg_cli_stems_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "a");
    fs::create_directories(dir / "b");
    fs::copy_file(example("gooch_sphere.json"), dir / "a" / "g.json");
    fs::copy_file(example("marble.json"), dir / "b" / "g.json");
    CliRun r = run("render " + (dir / "a" / "g.json").string() + " " + (dir / "b" / "g.json").string() + " --size 16 -o " +
                   (dir / "out").string());
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("would both be written to"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "out" / "g.png")) << "nothing is rendered before the batch is known to be sound";
    fs::remove_all(dir);
}

// Custom code that only the driver refuses (a second main) was exit 3, a system failure.
TEST(Cli, ADriverOnlyCustomCodeErrorIsTheGraphsExit1) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("sg_cli_driver_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const nlohmann::json graph = {
        {"format", "shadegraph"},
        {"version", 1},
        {"nodes",
         {{{"id", "c"}, {"type", "custom"}, {"settings", {{"code", "void f(vec3 a, out vec3 c) {\n    c = a;\n}\nvoid main() {}\n"}}}},
          {{"id", "out"}, {"type", "output"}, {"inputs", {{"color", {{"link", "c.c"}}}}}}}}};
    std::ofstream(dir / "g.json") << graph.dump();
    CliRun r = run("render " + (dir / "g.json").string() + " --size 16 -o " + (dir / "g.png").string());
    EXPECT_EQ(r.code, 1) << r.output;
    fs::remove_all(dir);
}

// 33 textures gave a GL error naming no node.
TEST(Cli, MoreTexturesThanTextureUnitsIsAnErrorNamingTheNodes) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("sg_cli_units_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    nlohmann::json nodes = nlohmann::json::array();
    std::string sum = "t0.color";
    for (int i = 0; i < 33; ++i) {
        const std::string id = "t" + std::to_string(i);
        nodes.push_back({{"id", id}, {"type", "texture"}, {"settings", {{"file", example("textures/checker.png")}}}});
        if (i > 0) {
            nodes.push_back({{"id", "s" + std::to_string(i)}, {"type", "add"}, {"inputs", {{"a", {{"link", sum}}}, {"b", {{"link", id + ".color"}}}}}});
            sum = "s" + std::to_string(i) + ".value";
        }
    }
    nodes.push_back({{"id", "out"}, {"type", "output"}, {"inputs", {{"color", {{"link", sum}}}}}});
    std::ofstream(dir / "g.json") << nlohmann::json{{"format", "shadegraph"}, {"version", 1}, {"nodes", nodes}}.dump();
    CliRun r = run("validate " + (dir / "g.json").string());
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_NE(r.output.find("33 textures, more than the 32 texture units"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("\"t32\""), std::string::npos) << r.output;
    fs::remove_all(dir);
}

// Batches of graphs from elsewhere: --confine keeps every file they name under their own folder.
TEST(Cli, RenderConfineRefusesFilesOutsideTheGraphsFolder) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("sg_cli_confine_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "graphs" / "textures");
    const fs::path texture = example("textures/checker.png");
    fs::copy_file(texture, dir / "outside.png");
    fs::copy_file(texture, dir / "graphs" / "textures" / "inside.png");
    fs::create_symlink(dir / "outside.png", dir / "graphs" / "textures" / "sneaky.png");
    auto graphUsing = [&](const std::string& name, const std::string& file) {
        const nlohmann::json graph = {
            {"format", "shadegraph"},
            {"version", 1},
            {"nodes",
             {{{"id", "tex"}, {"type", "texture"}, {"settings", {{"file", file}}}},
              {{"id", "out"}, {"type", "output"}, {"inputs", {{"color", {{"link", "tex.color"}}}}}}}}};
        std::ofstream(dir / "graphs" / name) << graph.dump();
        return (dir / "graphs" / name).string();
    };
    const std::string inside = graphUsing("inside.json", "textures/inside.png");
    CliRun ok = run("render " + inside + " --confine --size 16 -o " + (dir / "out").string());
    EXPECT_EQ(ok.code, 0) << ok.output;
    for (const std::string& file : {std::string("../outside.png"), (dir / "outside.png").string(), std::string("textures/sneaky.png")}) {
        CliRun r = run("render " + graphUsing("outside.json", file) + " --confine --size 16 -o " + (dir / "out").string());
        EXPECT_EQ(r.code, 1) << file << ": " << r.output;
        EXPECT_NE(r.output.find("node \"tex\" (texture): setting \"file\": \"" + file + "\" is outside the graph's folder"),
                  std::string::npos)
            << r.output;
        CliRun free = run("render " + (dir / "graphs" / "outside.json").string() + " --size 16 -o " + (dir / "out").string());
        EXPECT_EQ(free.code, 0) << "without --confine the file is used: " << free.output;
    }
    fs::remove_all(dir);
}

TEST(Cli, RenderShowsAGraphOnAMeshFileAndRefusesBadOnes) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("sg_cli_mesh_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "models");
    // A unit quad, once with texture coordinates and once without, and an OBJ that points past its vertices.
    std::ofstream(dir / "models" / "quad.obj") << "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
                                                  "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3 4/4\n";
    std::ofstream(dir / "models" / "bare.obj") << "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3 4\n";
    std::ofstream(dir / "models" / "broken.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n";
    auto graphOn = [&](const std::string& name, int version, const std::string& mesh) {
        const nlohmann::json graph = {
            {"format", "shadegraph"},
            {"version", version},
            {"preview", {{"mesh", mesh}}},
            {"nodes",
             {{{"id", "c"}, {"type", "checker"}},
              {{"id", "out"}, {"type", "output"}, {"inputs", {{"color", {{"link", "c.color"}}}}}}}}};
        std::ofstream(dir / name) << graph.dump();
        return (dir / name).string();
    };
    const std::string out = (dir / "out").string();

    CliRun ok = run("render " + graphOn("quad.json", 2, "models/quad.obj") + " --size 32 -o " + out);
    EXPECT_EQ(ok.code, 0) << ok.output;
    EXPECT_TRUE(fs::exists(dir / "out" / "quad.png")) << ok.output;
    EXPECT_EQ(ok.output.find("warning"), std::string::npos) << ok.output;

    CliRun old = run("render " + graphOn("old.json", 1, "models/quad.obj") + " --size 32 -o " + out);
    EXPECT_EQ(old.code, 1) << old.output;
    EXPECT_NE(old.output.find("needs format version 2"), std::string::npos) << old.output;

    CliRun bare = run("render " + graphOn("bare.json", 2, "models/bare.obj") + " --size 32 -o " + out);
    EXPECT_EQ(bare.code, 0) << bare.output;
    EXPECT_NE(bare.output.find("bare.obj has no texture coordinates"), std::string::npos) << bare.output;
    EXPECT_NE(bare.output.find("nodes that read (s, t): c"), std::string::npos) << bare.output;

    CliRun broken = run("render " + graphOn("broken.json", 2, "models/broken.obj") + " --size 32 -o " + out);
    EXPECT_EQ(broken.code, 1) << broken.output;
    EXPECT_NE(broken.output.find("broken.obj"), std::string::npos) << broken.output;
    EXPECT_FALSE(fs::exists(dir / "out" / "broken.png")) << "no image for a mesh that cannot be read";

    CliRun missing = run("render " + graphOn("missing.json", 2, "models/gone.obj") + " --size 32 -o " + out);
    EXPECT_EQ(missing.code, 1) << missing.output;
    EXPECT_NE(missing.output.find("mesh file not found"), std::string::npos) << missing.output;
    EXPECT_NE(missing.output.find("gone.obj"), std::string::npos) << missing.output;

    // --mesh takes a file too (relative to where the command runs), and an unknown name is usage.
    CliRun flag = run("render " + example("checker_floor.json") + " --mesh " + (dir / "models" / "quad.obj").string() +
                      " --size 32 -o " + out);
    EXPECT_EQ(flag.code, 0) << flag.output;
    CliRun unknown = run("render " + example("checker_floor.json") + " --mesh teapot --size 32 -o " + out);
    EXPECT_EQ(unknown.code, 2) << unknown.output;
    EXPECT_NE(unknown.output.find("or a mesh file: .obj"), std::string::npos) << unknown.output;
    CliRun gone = run("render " + example("checker_floor.json") + " --mesh " + (dir / "nowhere.obj").string() +
                      " --size 32 -o " + out);
    EXPECT_EQ(gone.code, 1) << gone.output;
    EXPECT_NE(gone.output.find("nowhere.obj"), std::string::npos) << gone.output;
    fs::remove_all(dir);
}

// A graph that never finishes (a custom loop llvmpipe would run for hours) used to hold the batch
// for good. Past --timeout it fails and the rest renders (in a new process: a draw cannot be stopped).
TEST(Cli, RenderTimeoutFailsThatGraphAndTheBatchGoesOn) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("sg_cli_timeout_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string code =
        "void slow(vec3 a, out vec3 c) {\n    float x = a.x;\n"
        "    for (int i = 0; i < 200000000; ++i) x = sin(x + float(i) * 1e-7);\n    c = vec3(x);\n}\n";
    const nlohmann::json graph = {
        {"format", "shadegraph"},
        {"version", 1},
        {"nodes",
         {{{"id", "n"}, {"type", "normal"}},
          {{"id", "s"}, {"type", "custom"}, {"inputs", {{"a", {{"link", "n.value"}}}}}, {"settings", {{"code", code}}}},
          {{"id", "out"}, {"type", "output"}, {"inputs", {{"color", {{"link", "s.c"}}}}}}}}};
    std::ofstream(dir / "slow_a.json") << graph.dump();
    std::ofstream(dir / "slow_b.json") << graph.dump();
    CliRun r = run("render " + (dir / "slow_a.json").string() + " " + example("gooch_sphere.json") + " " +
                   (dir / "slow_b.json").string() + " " + example("marble.json") + " --size 32 --timeout 2 -o " +
                   (dir / "out").string());
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_NE(r.output.find("slow_a.json: error: took longer than --timeout 2 s"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("slow_b.json: error: took longer than --timeout 2 s"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("2 of 4 graphs failed"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::exists(dir / "out" / "gooch_sphere.png"));
    EXPECT_TRUE(fs::exists(dir / "out" / "marble.png"));
    EXPECT_FALSE(fs::exists(dir / "out" / "slow_a.png"));
    fs::remove_all(dir);
}

// Pipelines changed a value by rewriting the JSON themselves; --set does it, type-checked.
TEST(Cli, RenderSetOverridesValuesOfEveryGraphAndChecksThem) {
    namespace fs = std::filesystem;
    const fs::path out = fs::temp_directory_path() / ("sg_cli_set_" + std::to_string(::getpid()) + ".png");
    CliRun ok = run("render " + example("bumpy_orange.json") + " --set shade.kd=0.1,0.4,1 --set n.scale=10 --size 16 -o " +
                    out.string());
    EXPECT_EQ(ok.code, 0) << ok.output;
    EXPECT_TRUE(fs::exists(out));
    CliRun shape = run("render " + example("bumpy_orange.json") + " --set shade.kd=1,2 --size 16 -o " + out.string());
    EXPECT_EQ(shape.code, 1) << shape.output;
    EXPECT_NE(shape.output.find("input \"kd\" expects vec3 (3 numbers, comma-separated), got \"1,2\""), std::string::npos)
        << shape.output;
    CliRun malformed = run("render " + example("bumpy_orange.json") + " --set kd --size 16 -o " + out.string());
    EXPECT_EQ(malformed.code, 2) << malformed.output;
    fs::remove(out);
}

// A group's instances take --set and --variations like any node; a path reaches inside a group.
TEST(Cli, RenderSetAndVariationsReachGroupInstancesAndInsideGroups) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("sg_cli_groups_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    auto bytes = [](const fs::path& file) {
        std::ifstream in(file, std::ios::binary);
        return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    };
    const std::string graph = example("grouped_orange.json");
    ASSERT_EQ(run("render " + graph + " --size 32 --manifest none -o " + (dir / "plain.png").string()).code, 0);
    CliRun inside = run("render " + graph + " --size 32 --manifest none --set coarse.scale=3 --set fine/uv.scale=1,1 -o " +
                        (dir / "set.png").string());
    ASSERT_EQ(inside.code, 0) << inside.output;
    EXPECT_NE(bytes(dir / "set.png"), bytes(dir / "plain.png"));
    CliRun missing = run("render " + graph + " --size 32 --set coarse/nope.scale=3 -o " + (dir / "x.png").string());
    EXPECT_EQ(missing.code, 1);
    EXPECT_NE(missing.output.find("no node \"nope\" in group \"orange_skin\""), std::string::npos) << missing.output;
    EXPECT_FALSE(fs::exists(dir / "x.png"));
    CliRun varied = run("render " + graph + " --size 16 --variations 2 --seed 5 --vary coarse.strength -o " + dir.string());
    ASSERT_EQ(varied.code, 0) << varied.output;
    EXPECT_NE(bytes(dir / "manifest.jsonl").find("\"coarse.strength\""), std::string::npos) << bytes(dir / "manifest.jsonl");
    CliRun cut = run("compile " + graph + " --node coarse");
    EXPECT_EQ(cut.code, 0) << cut.output;
    EXPECT_NE(cut.output.find("preview of \"coarse.normal\""), std::string::npos);
    fs::remove_all(dir);
}

// A library folder on --library or SHADEGRAPH_LIBRARY_PATH: its groups and node definitions are
// types like the built-in ones, listed with their files; a broken file is named and the rest load.
TEST(Cli, RenderFindsGroupsAndNodesInLibrariesOnTheSearchPath) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("sg_cli_library_" + std::to_string(::getpid()));
    const fs::path lib = dir / "lib";
    fs::create_directories(lib);
    fs::copy_file(testing_support::examplesDir() / "library" / "patterns.json", lib / "patterns.json");
    auto write = [](const fs::path& file, const std::string& text) { std::ofstream(file, std::ios::binary) << text; };
    write(lib / "warm.json", R"({"name": "warm", "category": "Studio", "doc": "A colour pushed towards orange.",
        "function": "nd_warm", "inputs": [{"name": "c", "type": "vec3", "default": [0.5, 0.5, 0.5]}],
        "outputs": [{"name": "value", "type": "vec3"}]})");
    write(lib / "warm.glsl", "void nd_warm(vec3 c, out vec3 value) { value = c * vec3(1.0, 0.7, 0.4); }\n");
    write(lib / "broken.json", "{\"groups\": ");
    const fs::path graph = dir / "uses_library.json";
    write(graph, R"({"format": "shadegraph", "version": 2, "nodes": [
        {"id": "wood", "type": "wobbly_stripes", "inputs": {"scale": 14}},
        {"id": "w", "type": "warm", "inputs": {"c": {"link": "wood.color"}}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "w.value"}}}]})");

    CliRun listed = run("nodes --library " + lib.string());
    EXPECT_EQ(listed.code, 0) << listed.output;
    EXPECT_NE(listed.output.find("wobbly_stripes - "), std::string::npos) << listed.output;
    EXPECT_NE(listed.output.find("[group from " + (lib / "patterns.json").string() + "]"), std::string::npos) << listed.output;
    EXPECT_NE(listed.output.find("[node from " + (lib / "warm.json").string() + "]"), std::string::npos) << listed.output;
    EXPECT_NE(listed.output.find((lib / "broken.json").string() + ": error: malformed JSON"), std::string::npos) << listed.output;
    EXPECT_NE(listed.output.find("  noise - "), std::string::npos) << "the built-in types are still there";

    CliRun rendered = run("render --library " + lib.string() + " " + graph.string() + " --size 16 -o " + (dir / "a.png").string());
    EXPECT_EQ(rendered.code, 0) << rendered.output;
    EXPECT_TRUE(fs::exists(dir / "a.png"));
    CliRun fromEnvironment = run("render " + graph.string() + " --size 16 -o " + (dir / "b.png").string());
    EXPECT_EQ(fromEnvironment.code, 1) << "no library, no such types";
    EXPECT_NE(fromEnvironment.output.find("unknown node type \"wobbly_stripes\""), std::string::npos) << fromEnvironment.output;
    EXPECT_NE(fromEnvironment.output.find("library search path"), std::string::npos) << fromEnvironment.output;
    CliRun withPath = run("validate " + graph.string() + " 2>&1; SHADEGRAPH_LIBRARY_PATH=/nowhere:" + lib.string() + " " +
                          std::string(SHADEGRAPH_CLI) + " validate " + graph.string());
    EXPECT_NE(withPath.output.find(graph.string() + ": ok"), std::string::npos) << withPath.output;
    EXPECT_NE(withPath.output.find("/nowhere: warning: library folder not found"), std::string::npos) << withPath.output;
    CliRun compiled = run("compile --library " + lib.string() + " " + graph.string());
    EXPECT_EQ(compiled.code, 0) << compiled.output;
    EXPECT_NE(compiled.output.find("void g_wobbly_stripes("), std::string::npos);
    fs::remove_all(dir);
}

// `bake` writes a node's output over texture space; its pixels are checked against closed forms in
// tests/render/bake_test.cpp. Here: the files, --set, --variations and the refusals.
TEST(Cli, RenderBakeWritesANodeOverTextureSpace) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("sg_cli_bake_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    auto bytes = [](const fs::path& file) {
        std::ifstream in(file, std::ios::binary);
        return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    };
    const std::string graph = example("marble.json");
    CliRun png = run("bake " + graph + " --node color --size 32 -o " + (dir / "marble.png").string());
    ASSERT_EQ(png.code, 0) << png.output;
    CliRun exr = run("bake " + graph + " --node color.value --size 32 -o " + (dir / "marble.exr").string());
    ASSERT_EQ(exr.code, 0) << exr.output;
    EXPECT_EQ(bytes(dir / "marble.exr").substr(0, 4), std::string("\x76\x2f\x31\x01")) << "an OpenEXR file";
    CliRun set = run("bake " + graph + " --node color --size 32 --set turb.scale=9 -o " + (dir / "set.png").string());
    ASSERT_EQ(set.code, 0) << set.output;
    EXPECT_NE(bytes(dir / "set.png"), bytes(dir / "marble.png"));
    CliRun varied = run("bake " + graph + " --node color --size 16 --variations 3 --seed 2 -o " + (dir / "many").string());
    ASSERT_EQ(varied.code, 0) << varied.output;
    EXPECT_TRUE(fs::exists(dir / "many" / "marble_v0002.png"));
    // A manifest beside the images, as render's: a line per baked image with its node, values and timings.
    auto lines = [&](const fs::path& file) {
        std::vector<nlohmann::json> out;
        std::istringstream in(bytes(file));
        for (std::string line; std::getline(in, line);) out.push_back(nlohmann::json::parse(line));
        return out;
    };
    const std::vector<nlohmann::json> variations = lines(dir / "many" / "manifest.jsonl");
    ASSERT_EQ(variations.size(), 3u) << bytes(dir / "many" / "manifest.jsonl");
    std::set<int> numbers;
    for (const nlohmann::json& line : variations) {
        numbers.insert(line["variation"].get<int>());
        EXPECT_EQ(line["node"], "color");
        EXPECT_EQ(line["seed"], 2);
        EXPECT_EQ(line["size"], 16);
        EXPECT_EQ(line["graph_hash"].get<std::string>().rfind("fnv1a64:", 0), 0u);
        EXPECT_TRUE(fs::exists(line["image"].get<std::string>())) << line;
        EXPECT_FALSE(line["values"].empty()) << "the sampled values: " << line;
        EXPECT_FALSE(line["values"].contains("shade.ks")) << "the shading, which the pattern does not read, is not sampled: " << line;
        EXPECT_TRUE(line["values"].contains("turb.scale")) << line;
        for (const char* phase : {"prepare", "draw", "encode"}) EXPECT_GE(line["timings"][phase].get<double>(), 0.0) << line;
    }
    EXPECT_EQ(numbers, (std::set<int>{0, 1, 2}));
    const std::vector<nlohmann::json> single = lines(dir / "manifest.jsonl");
    ASSERT_EQ(single.size(), 3u) << "the three single bakes, each a line beside its image";
    EXPECT_EQ(single[2]["set"]["turb.scale"], "9");
    EXPECT_FALSE(single[0].contains("variation"));
    ASSERT_EQ(run("bake " + graph + " --node color --size 8 --manifest none -o " + (dir / "quiet.png").string()).code, 0);
    EXPECT_EQ(lines(dir / "manifest.jsonl").size(), 3u) << "--manifest none adds no line";
    CliRun missing = run("bake " + graph + " --node nothing --size 16 -o " + (dir / "x.png").string());
    EXPECT_EQ(missing.code, 1);
    EXPECT_NE(missing.output.find("--node nothing"), std::string::npos) << missing.output;
    CliRun badSize = run("bake " + graph + " --node color --size 0 -o " + (dir / "x.png").string());
    EXPECT_EQ(badSize.code, 2) << badSize.output;
    CliRun oneFile = run("bake " + graph + " --node color --variations 2 -o " + (dir / "x.png").string());
    EXPECT_EQ(oneFile.code, 2) << oneFile.output;
    EXPECT_FALSE(fs::exists(dir / "x.png"));
    fs::remove_all(dir);
}

TEST(Cli, CompiledExamplesPassGlslangValidator) {
    // The Khronos reference compiler as a separate program, on what `compile` prints for each stage.
    const auto dir = std::filesystem::temp_directory_path() / "sg_cli_glslang";
    std::filesystem::create_directories(dir);
    for (const auto& file : testing_support::exampleFiles()) {
        for (const char* stage : {"vertex", "fragment"}) {
            const auto shader = dir / (testing_support::testName(file) + (stage[0] == 'v' ? ".vert" : ".frag"));
            CliRun c = run("compile " + example(file) + " --stage " + stage + " -o " + shader.string());
            ASSERT_EQ(c.code, 0) << file << ": " << c.output;
            const int status = std::system(("glslangValidator " + shader.string() + " > /dev/null").c_str());
            EXPECT_EQ(status, 0) << "glslangValidator rejects " << shader.string();
        }
    }
    std::filesystem::remove_all(dir);
}

TEST(Cli, RenderBatchGoesOnPastAFailureAndExits1) {
    const auto dir = std::filesystem::temp_directory_path() / "sg_cli_render";
    std::filesystem::remove_all(dir);
    CliRun r = run("render " + example("blinn_phong_sphere.json") + " " + bad("missing_texture.json") + " " +
                   example("toon_outline.json") + " -o " + dir.string() + " --size 32 --samples 1");
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_TRUE(std::filesystem::file_size(dir / "blinn_phong_sphere.png") > 0);
    EXPECT_TRUE(std::filesystem::file_size(dir / "toon_outline.png") > 0) << "the batch goes on after a failure";
    EXPECT_FALSE(std::filesystem::exists(dir / "missing_texture.png"));
    EXPECT_NE(r.output.find("node \"tex\""), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("1 of 3 graphs failed"), std::string::npos) << r.output;
    size_t files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.path().filename() != "manifest.jsonl";
    EXPECT_EQ(files, 2u) << "no temporary or partial file left";
    std::ifstream manifest(dir / "manifest.jsonl");
    std::string line;
    size_t lines = 0;
    while (std::getline(manifest, line)) {
        ++lines;
        const nlohmann::json entry = nlohmann::json::parse(line);
        EXPECT_NE(entry["image"].get<std::string>().find(".png"), std::string::npos) << line;
        EXPECT_EQ(entry["graph_hash"].get<std::string>().rfind("fnv1a64:", 0), 0u) << line;
    }
    EXPECT_EQ(lines, 2u) << "a line per image written, none for the graph that failed";
    CliRun one = run("render " + example("gooch_sphere.json") + " -o " + (dir / "g.exr").string() + " --size 16");
    EXPECT_EQ(one.code, 0) << one.output;
    EXPECT_TRUE(std::filesystem::exists(dir / "g.exr"));
    EXPECT_EQ(run("render " + example("gooch_sphere.json") + " " + example("marble.json") + " -o " + (dir / "x.png").string()).code, 2)
        << "one image for two graphs is a usage error";
    std::filesystem::remove_all(dir);
}

// Images are encoded on a thread of their own while the next draws: one that cannot be written
// (here its name is taken by a folder) fails alone, with no manifest line, and the batch goes on.
TEST(Cli, RenderReportsAnImageItCannotWriteAndGoesOn) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("sg_cli_unwritable_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "marble.png");
    CliRun r = run("render " + example("gooch_sphere.json") + " " + example("marble.json") + " " + example("toon_outline.json") +
                   " -o " + dir.string() + " --size 16 --samples 1");
    EXPECT_EQ(r.code, 3) << r.output;
    EXPECT_NE(r.output.find("marble.json: error: "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("1 of 3 graphs failed"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::is_regular_file(dir / "gooch_sphere.png"));
    EXPECT_TRUE(fs::is_regular_file(dir / "toon_outline.png"));
    std::ifstream manifest(dir / "manifest.jsonl");
    std::set<std::string> images;
    for (std::string line; std::getline(manifest, line);) images.insert(fs::path(nlohmann::json::parse(line)["image"].get<std::string>()).filename());
    EXPECT_EQ(images, (std::set<std::string>{"gooch_sphere.png", "toon_outline.png"}));
    size_t leftovers = 0;
    for (const auto& e : fs::directory_iterator(dir)) leftovers += e.path().extension() == ".tmp";
    EXPECT_EQ(leftovers, 0u) << "no temporary file left behind";
    fs::remove_all(dir);
}

std::string readBytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// --shard i/N as N separate processes into one folder renders each job exactly once: the union is
// the unsharded run, image for image; --skip-existing then redoes only what is missing.
TEST(Cli, RenderShardsTogetherCoverTheBatchOnceAndSkipExistingResumesIt) {
    const auto dir = std::filesystem::temp_directory_path() / ("sg_cli_shard_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::string graphs;
    const std::vector<std::string> names{"blinn_phong_sphere", "gooch_sphere", "toon_outline", "marble", "waves", "checker_floor"};
    for (const std::string& name : names) graphs += " " + example(name + ".json");
    const std::string common = " --size 16 --samples 1 -q";
    ASSERT_EQ(run("render" + graphs + " -o " + (dir / "whole").string() + common).code, 0);
    size_t rendered = 0;
    for (int i = 0; i < 4; ++i) {
        const CliRun r = run("render" + graphs + " -o " + (dir / "sharded").string() + common + " --shard " + std::to_string(i) + "/4");
        EXPECT_EQ(r.code, 0) << r.output;
        size_t files = 0;
        for (const auto& e : std::filesystem::directory_iterator(dir / "sharded")) files += e.path().extension() == ".png";
        EXPECT_EQ(files - rendered, i < 2 ? 2u : 1u) << "shard " << i << " renders jobs i and i + 4 of the six";
        rendered = files;
    }
    for (const std::string& name : names)
        EXPECT_EQ(readBytes(dir / "sharded" / (name + ".png")), readBytes(dir / "whole" / (name + ".png"))) << name;
    // The shards' manifests together are the whole run's, line for line (order, timings, the
    // shard and the folder aside).
    auto manifestLines = [](const std::filesystem::path& file) {
        std::multiset<std::string> lines;
        std::ifstream in(file);
        for (std::string line; std::getline(in, line);) {
            nlohmann::json entry = nlohmann::json::parse(line);
            entry.erase("seconds");
            entry.erase("timings");
            entry.erase("shard");
            entry["image"] = std::filesystem::path(entry["image"].get<std::string>()).filename().string();
            lines.insert(entry.dump());
        }
        return lines;
    };
    std::multiset<std::string> sharded;
    for (int i = 0; i < 4; ++i) {
        const auto part = manifestLines(dir / "sharded" / ("manifest.shard-" + std::to_string(i) + "-of-4.jsonl"));
        sharded.insert(part.begin(), part.end());
    }
    EXPECT_EQ(sharded, manifestLines(dir / "whole" / "manifest.jsonl"));
    EXPECT_EQ(sharded.size(), names.size());

    // A killed batch: two images missing. --skip-existing renders those and leaves the rest.
    std::filesystem::remove(dir / "whole" / "marble.png");
    std::filesystem::remove(dir / "whole" / "waves.png");
    const auto kept = std::filesystem::last_write_time(dir / "whole" / "gooch_sphere.png");
    const CliRun resumed = run("render" + graphs + " -o " + (dir / "whole").string() + " --size 16 --samples 1 --skip-existing");
    EXPECT_EQ(resumed.code, 0) << resumed.output;
    EXPECT_NE(resumed.output.find("4 of 6 images existed already and were skipped"), std::string::npos) << resumed.output;
    EXPECT_EQ(readBytes(dir / "whole" / "marble.png"), readBytes(dir / "sharded" / "marble.png"));
    EXPECT_EQ(std::filesystem::last_write_time(dir / "whole" / "gooch_sphere.png"), kept) << "an existing image is not touched";
    EXPECT_EQ(manifestLines(dir / "whole" / "manifest.jsonl").size(), names.size() + 2) << "the resumed run adds its two lines";

    ASSERT_EQ(run("render " + example("marble.json") + " -o " + (dir / "bare").string() + common + " --manifest none").code, 0);
    EXPECT_TRUE(std::filesystem::exists(dir / "bare" / "marble.png"));
    EXPECT_FALSE(std::filesystem::exists(dir / "bare" / "manifest.jsonl")) << "--manifest none writes none";

    for (const char* bad : {"4/4", "1", "a/3", "0/0", "-1/2"}) {
        const CliRun r = run("render" + graphs + " -o " + (dir / "x").string() + " --shard " + bad);
        EXPECT_EQ(r.code, 2) << bad << ": " << r.output;
        EXPECT_NE(r.output.find("--shard must be i/N"), std::string::npos) << r.output;
    }
    std::filesystem::remove_all(dir);
}

// --variations N --seed S: each image's values come from the seed and its number alone (the same in
// any shard), lie within the inputs' UI ranges, and are in the manifest; another seed, other values.
TEST(Cli, RenderVariationsAreReproducibleFromTheSeedAndStayInTheirRanges) {
    const auto dir = std::filesystem::temp_directory_path() / ("sg_cli_variations_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    const std::string graph = example("bumpy_orange.json");
    const std::string common = " --size 16 --samples 1 -q --variations 4";
    auto valuesIn = [](const std::filesystem::path& folder) {
        std::map<long, nlohmann::json> values;
        for (const auto& e : std::filesystem::directory_iterator(folder)) {
            if (e.path().extension() != ".jsonl") continue;
            std::ifstream in(e.path());
            for (std::string line; std::getline(in, line);) {
                const nlohmann::json entry = nlohmann::json::parse(line);
                values[entry["variation"].get<long>()] = entry["values"];
            }
        }
        return values;
    };
    ASSERT_EQ(run("render " + graph + " -o " + (dir / "a").string() + common + " --seed 7").code, 0);
    ASSERT_EQ(run("render " + graph + " -o " + (dir / "b").string() + common + " --seed 7 --shard 1/2").code, 0);
    ASSERT_EQ(run("render " + graph + " -o " + (dir / "b").string() + common + " --seed 7 --shard 0/2").code, 0);
    ASSERT_EQ(run("render " + graph + " -o " + (dir / "c").string() + common + " --seed 8").code, 0);
    const auto a = valuesIn(dir / "a"), b = valuesIn(dir / "b"), c = valuesIn(dir / "c");
    ASSERT_EQ(a.size(), 4u);
    EXPECT_EQ(a, b) << "the same values whatever the shard and the order";
    for (int v = 0; v < 4; ++v) {
        const std::string name = "bumpy_orange_v000" + std::to_string(v) + ".png";
        EXPECT_EQ(readBytes(dir / "a" / name), readBytes(dir / "b" / name)) << name;
        EXPECT_NE(a.at(v), c.at(v)) << "another seed gives other values";
    }
    EXPECT_NE(a.at(0), a.at(1)) << "each variation its own values";
    // Every value within its input's UI range.
    const graph::LoadResult loaded = graph::loadGraphFile(graph);
    ASSERT_TRUE(loaded.ok());
    size_t checked = 0;
    for (const auto& [variation, values] : a)
        for (const auto& [key, value] : values.items()) {
            const size_t dot = key.rfind('.');
            const graph::Node* node = loaded.graph.find(key.substr(0, dot));
            ASSERT_TRUE(node) << key;
            const graph::InputDef* in = graph::NodeRegistry::builtin().resolve(*node)->findInput(key.substr(dot + 1));
            ASSERT_TRUE(in && in->min && in->max) << key;
            for (const double x : value.is_array() ? value.get<std::vector<double>>() : std::vector<double>{value.get<double>()}) {
                EXPECT_GE(x, *in->min) << key;
                EXPECT_LE(x, *in->max) << key;
                ++checked;
            }
        }
    EXPECT_GT(checked, 20u);
    EXPECT_EQ(run("render " + graph + " -o " + (dir / "one.png").string() + " --variations 2").code, 2) << "two images, one file";
    std::filesystem::remove_all(dir);
}

// --vary names what varies: only those inputs, each in the range given or its UI range, the same
// value for an input as without --vary when the range is the same; a bad --vary is an error naming it.
TEST(Cli, RenderVaryVariesOnlyTheNamedInputsInTheirRanges) {
    const auto dir = std::filesystem::temp_directory_path() / ("sg_cli_vary_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    const std::string graph = example("bumpy_orange.json");
    const std::string common = " --size 16 --samples 1 -q --variations 3 --seed 5";
    auto valuesIn = [](const std::filesystem::path& folder) {
        std::map<long, nlohmann::json> values;
        std::ifstream in(folder / "manifest.jsonl");
        for (std::string line; std::getline(in, line);) {
            const nlohmann::json entry = nlohmann::json::parse(line);
            values[entry["variation"].get<long>()] = entry["values"];
        }
        return values;
    };
    ASSERT_EQ(run("render " + graph + " -o " + (dir / "all").string() + common).code, 0);
    const CliRun some = run("render " + graph + " -o " + (dir / "some").string() + common +
                            " --vary bump.strength=0.1:0.2 --vary shade.shininess");
    ASSERT_EQ(some.code, 0) << some.output;
    const auto all = valuesIn(dir / "all"), named = valuesIn(dir / "some");
    ASSERT_EQ(named.size(), 3u);
    for (const auto& [variation, values] : named) {
        EXPECT_EQ(values.size(), 2u) << values.dump();
        const double strength = values.at("bump.strength").get<double>();
        EXPECT_GE(strength, 0.1);
        EXPECT_LE(strength, 0.2);
        EXPECT_EQ(values.at("shade.shininess"), all.at(variation).at("shade.shininess")) << "its UI range: the same value";
    }
    for (const char* bad : {"bump", "bump.strength=1", "bump.strength=2:1", "bump.strength=a:b"}) {
        const CliRun r = run("render " + graph + " -o " + (dir / "bad").string() + common + " --vary " + bad);
        EXPECT_EQ(r.code, 2) << bad << ": " << r.output;
        EXPECT_NE(r.output.find(std::string("--vary ") + bad), std::string::npos) << r.output;
    }
    for (const char* wrong : {"ghost.value", "bump.nothing", "bump.height"}) {
        const CliRun r = run("render " + graph + " -o " + (dir / "wrong").string() + common + " --vary " + wrong);
        EXPECT_EQ(r.code, 1) << wrong << ": " << r.output;
        EXPECT_NE(r.output.find(std::string("--vary ") + wrong), std::string::npos) << r.output;
        EXPECT_FALSE(std::filesystem::exists(dir / "wrong" / "bumpy_orange_v0000.png")) << "no image for a graph in error";
    }
    EXPECT_EQ(run("render " + graph + " -o " + (dir / "x").string() + " --vary bump.strength").code, 2) << "--vary without --variations";
    std::filesystem::remove_all(dir);
}

// --frames A:B --fps F renders frame k at time k / F: frame 3 at 4 fps of a graph showing `time`
// is, byte for byte, the same graph showing the constant 0.75.
TEST(Cli, RenderFramesDrawTheGraphAtTimeFrameOverFps) {
    const auto dir = std::filesystem::temp_directory_path() / ("sg_cli_frames_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const std::string head = R"({"format": "shadegraph", "version": 1, "nodes": [)";
    std::ofstream(dir / "clock.json") << head << R"({"id": "t", "type": "time"},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "t.value"}}}]})";
    std::ofstream(dir / "still.json") << head << R"({"id": "t", "type": "constant", "inputs": {"value": 0.75}},
        {"id": "out", "type": "output", "inputs": {"color": {"link": "t.value"}}}]})";
    const std::string common = " --size 16 --samples 1 -q";
    const CliRun frames = run("render " + (dir / "clock.json").string() + " -o " + (dir / "seq").string() + common + " --frames 2:3 --fps 4");
    ASSERT_EQ(frames.code, 0) << frames.output;
    ASSERT_EQ(run("render " + (dir / "still.json").string() + " -o " + (dir / "still.png").string() + common).code, 0);
    EXPECT_TRUE(std::filesystem::exists(dir / "seq" / "clock_0002.png"));
    EXPECT_EQ(readBytes(dir / "seq" / "clock_0003.png"), readBytes(dir / "still.png"));
    EXPECT_NE(readBytes(dir / "seq" / "clock_0002.png"), readBytes(dir / "still.png")) << "frame 2 is at 0.5 s";
    std::ifstream manifest(dir / "seq" / "manifest.jsonl");
    std::string first;
    std::getline(manifest, first);
    EXPECT_EQ(nlohmann::json::parse(first)["time"].get<double>(), 0.5);
    for (const char* bad : {"3:2", "x", "1", "-1:2"}) EXPECT_EQ(run("render " + (dir / "clock.json").string() + " -o " + (dir / "x").string() + " --frames " + bad).code, 2) << bad;
    EXPECT_EQ(run("render " + (dir / "clock.json").string() + " -o " + (dir / "x").string() + " --frames 0:1 --fps 0").code, 2);
    std::filesystem::remove_all(dir);
}

// --sweep: an image per point, each the same as --set with that point's values.
TEST(Cli, RenderSweepDrawsEachPointAsSetWouldAndRefusesToFightSet) {
    const auto dir = std::filesystem::temp_directory_path() / ("sg_cli_sweep_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "sweep.json") << R"({"mode": "grid", "inputs": {"n.scale": [10, 40], "bump.strength": {"from": 0, "to": 0.02, "steps": 3}}})";
    const std::string graph = example("bumpy_orange.json"), common = " --size 16 --samples 1 -q";
    const CliRun swept = run("render " + graph + " -o " + (dir / "out").string() + common + " --sweep " + (dir / "sweep.json").string());
    ASSERT_EQ(swept.code, 0) << swept.output;
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / "bumpy_orange_s0005.png"));
    ASSERT_EQ(run("render " + graph + " -o " + (dir / "one.png").string() + common + " --set n.scale=40 --set bump.strength=0.01").code, 0);
    EXPECT_EQ(readBytes(dir / "out" / "bumpy_orange_s0004.png"), readBytes(dir / "one.png")) << "point 4 is scale 40, strength 0.01";
    const CliRun both = run("render " + graph + " -o " + (dir / "x").string() + " --set n.scale=3 --sweep " + (dir / "sweep.json").string());
    EXPECT_EQ(both.code, 2) << both.output;
    EXPECT_NE(both.output.find("both give n.scale"), std::string::npos) << both.output;
    std::ofstream(dir / "bad.json") << R"({"mode": "zip", "inputs": {"n.scale": [1, 2], "bump.strength": [1]}})";
    const CliRun bad = run("render " + graph + " -o " + (dir / "x").string() + " --sweep " + (dir / "bad.json").string());
    EXPECT_EQ(bad.code, 1) << bad.output;
    EXPECT_NE(bad.output.find("bad.json"), std::string::npos) << bad.output;
    std::filesystem::remove_all(dir);
}

}  // namespace
