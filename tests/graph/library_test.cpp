// Node libraries: reading folders on a search path, and a graph using their groups without
// saving them.
#include <fstream>

#include <gtest/gtest.h>

#include "codegen/codegen.h"
#include "graph/commands.h"
#include "graph/json_io.h"
#include "graph/library.h"
#include "graph/validate.h"
#include "tests/support/test_paths.h"

namespace {

using namespace graph;
namespace fs = std::filesystem;

const char* kUser = R"({"format": "shadegraph", "version": 2, "nodes": [
    {"id": "t", "type": "cell_tiles"},
    {"id": "out", "type": "output", "inputs": {"color": {"link": "t.color"}}}]})";

TEST(Library, TheSearchPathIsTheFoldersThenTheEnvironmentsInOrder) {
    const auto path = librarySearchPath({"a", "b"}, "c::d:");
    EXPECT_EQ(path, (std::vector<fs::path>{"a", "b", "c", "d"}));
    EXPECT_EQ(librarySearchPath({}, nullptr), std::vector<fs::path>{});
}

TEST(Library, AGraphUsesLibraryGroupsWithoutSavingThem) {
    const Library library = loadLibrary({testing_support::examplesDir() / "library"});
    for (const Diagnostic& d : library.problems) ADD_FAILURE() << d.format();
    ASSERT_EQ(library.groups.size(), 2u);
    LoadResult r = parseGraph(kUser);
    ASSERT_TRUE(r.ok());
    EXPECT_TRUE(addLibraryGroups(r.graph, library).empty());
    for (const Diagnostic& d : validateGraph(r.graph, library.types())) ADD_FAILURE() << d.format();
    const std::string saved = serializeGraph(r.graph);
    EXPECT_EQ(saved.find("\"groups\""), std::string::npos) << "the library's groups stay in the library";
    EXPECT_NE(saved.find("\"version\": 2"), std::string::npos) << "an instance of a group needs version 2";
    // Given again (a reload), the groups are not doubled.
    addLibraryGroups(r.graph, library);
    EXPECT_EQ(r.graph.groups.size(), 2u);
}

TEST(Library, TheFilesOwnGroupWinsWithAWarning) {
    const Library library = loadLibrary({testing_support::examplesDir() / "library"});
    LoadResult r = parseGraph(R"({"format": "shadegraph", "version": 2, "groups": {"cell_tiles": {
        "outputs": [{"name": "color", "type": "vec3"}],
        "nodes": [{"id": "o", "type": "group_output", "inputs": {"color": [1, 0, 0]}}]}}, "nodes": [
        {"id": "t", "type": "cell_tiles"}, {"id": "out", "type": "output", "inputs": {"color": {"link": "t.color"}}}]})");
    ASSERT_TRUE(r.ok());
    const std::vector<Diagnostic> notes = addLibraryGroups(r.graph, library);
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_EQ(notes[0].severity, Severity::Warning);
    EXPECT_NE(notes[0].message.find("the file's wins"), std::string::npos) << notes[0].message;
    EXPECT_TRUE(r.graph.findGroup("cell_tiles")->library.empty());
    EXPECT_TRUE(r.graph.findGroup("wobbly_stripes"));
}

TEST(Library, ABrokenFileIsNamedAndTheRestLoad) {
    const fs::path dir = fs::temp_directory_path() / ("sg_library_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
    fs::create_directories(dir);
    fs::copy_file(testing_support::examplesDir() / "library" / "patterns.json", dir / "patterns.json", fs::copy_options::overwrite_existing);
    std::ofstream(dir / "bad_group.json") << R"({"groups": {"g": {"inputs": [{"name": "a", "type": "T"}], "nodes": []}}})";
    std::ofstream(dir / "noise.json") << R"({"name": "noise", "category": "X", "doc": "d", "outputs": [{"name": "v", "type": "float", "expr": "1.0", "doc": "d"}]})";
    const Library library = loadLibrary({dir, dir / "missing"});
    EXPECT_EQ(library.groups.size(), 2u) << "patterns.json still loads";
    auto named = [&](const std::string& file, const std::string& text) {
        for (const Diagnostic& d : library.problems)
            if (d.file == (dir / file).string() && d.message.find(text) != std::string::npos) return true;
        return false;
    };
    EXPECT_TRUE(named("bad_group.json", "unknown port type") || named("bad_group.json", "must be one of float"));
    EXPECT_TRUE(named("noise.json", "name of a built-in node type"));
    EXPECT_TRUE(named("missing", "library folder not found"));
    // Groups that parse but are broken are dropped, and so are the groups that use them.
    std::ofstream(dir / "bad_group.json") << R"({"groups": {"empty": {"nodes": []},
        "user": {"nodes": [{"id": "e", "type": "empty"}, {"id": "o", "type": "group_output"}]},
        "cyc": {"nodes": [{"id": "c", "type": "cyc"}, {"id": "o", "type": "group_output"}]}}})";
    const Library again = loadLibrary({dir});
    EXPECT_EQ(again.groups.size(), 2u) << "only patterns.json's two";
    for (const char* text : {"\"empty\": the group has no group_output", "unknown node type \"empty\"", "\"cyc\" uses itself"}) {
        bool found = false;
        for (const Diagnostic& d : again.problems) found = found || (d.message.find(text) != std::string::npos && d.file == (dir / "bad_group.json").string());
        EXPECT_TRUE(found) << text;
    }
    EXPECT_EQ(&library.types(), &NodeRegistry::builtin()) << "no node definition loaded";
    fs::remove_all(dir);
}

TEST(Library, AnEditInsideALibraryGroupMakesItTheFilesOwnWithItsTexturesFound) {
    const fs::path dir = fs::temp_directory_path() / ("sg_library_tex_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
    fs::create_directories(dir / "lib");
    std::ofstream(dir / "lib" / "g.json") << R"({"groups": {"tex": {"outputs": [{"name": "c", "type": "vec4"}],
        "nodes": [{"id": "t", "type": "texture", "settings": {"file": "brick.png"}},
                  {"id": "o", "type": "group_output", "inputs": {"c": {"link": "t.color"}}}]}}})";
    const Library library = loadLibrary({dir / "lib"});
    ASSERT_EQ(library.groups.size(), 1u);
    LoadResult r = parseGraph(R"({"format": "shadegraph", "version": 2, "nodes": [{"id": "i", "type": "tex"}, {"id": "out", "type": "output"}]})",
                              "", dir);
    ASSERT_TRUE(r.ok());
    addLibraryGroups(r.graph, library);
    const std::string before = serializeGraph(r.graph);
    History history;
    history.execute(r.graph, inGroup("tex", moveNodes({"t"}, {10, 0})));
    const Group& g = *r.graph.findGroup("tex");
    EXPECT_TRUE(g.library.empty()) << "the file's own now, saved with it";
    EXPECT_EQ(g.nodes[0].setting("file")->get<std::string>(), (dir / "lib" / "brick.png").lexically_normal().generic_string())
        << "its texture is still the library's";
    EXPECT_NE(serializeGraph(r.graph).find("\"groups\""), std::string::npos);
    ASSERT_TRUE(history.undo(r.graph));
    EXPECT_EQ(r.graph.findGroup("tex")->library, (dir / "lib" / "g.json").string()) << "undo gives it back to the library";
    EXPECT_EQ(serializeGraph(r.graph), before);
    // An edit for a group that has gone meanwhile does nothing.
    r.graph.groups.clear();
    CommandPtr late = inGroup("tex", moveNodes({"t"}, {1, 0}));
    late->apply(r.graph);
    late->revert(r.graph);
    fs::remove_all(dir);
}

// "Save group to library": the group and the file's groups it uses as <folder>/<name>.json, read
// back by loadLibrary; its textures inside the folder named relative to it; the same group in the
// file and the library warns of nothing, an edited one does; what is not a group file is not
// replaced.
TEST(Library, AGroupSavedToALibraryLoadsFromItAsTheSameGroup) {
    const fs::path dir = fs::temp_directory_path() / ("sg_library_save_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
    fs::remove_all(dir);
    fs::create_directories(dir / "lib");
    LoadResult r = parseGraph(R"({"format": "shadegraph", "version": 2, "groups": {
        "tinted": {"category": "Mine", "inputs": [{"name": "k", "type": "float", "default": 0.5}],
                   "outputs": [{"name": "c", "type": "vec3"}],
                   "nodes": [{"id": "gi", "type": "group_input"},
                             {"id": "t", "type": "texture", "settings": {"file": "lib/brick.png"}},
                             {"id": "i", "type": "inner"},
                             {"id": "m", "type": "multiply", "inputs": {"a": {"link": "t.color"}, "b": {"link": "i.v"}}},
                             {"id": "go", "type": "group_output", "inputs": {"c": {"link": "m.value"}}}]},
        "inner": {"outputs": [{"name": "v", "type": "vec3"}],
                  "nodes": [{"id": "o", "type": "group_output", "inputs": {"v": [0.5, 0.25, 1]}}]},
        "unused": {"outputs": [{"name": "v", "type": "float"}], "nodes": [{"id": "o", "type": "group_output"}]}},
      "nodes": [{"id": "a", "type": "tinted"}, {"id": "out", "type": "output", "inputs": {"color": {"link": "a.c"}}}]})",
                              "", dir);
    ASSERT_TRUE(r.ok());
    std::ofstream(dir / "lib" / "brick.png") << "not read here";
    fs::path written;
    std::string error;
    ASSERT_TRUE(saveGroupToLibrary(r.graph, "tinted", dir / "lib", &written, &error)) << error;
    EXPECT_EQ(written, (dir / "lib" / "tinted.json").lexically_normal());

    const Library library = loadLibrary({dir / "lib"});
    for (const Diagnostic& d : library.problems) ADD_FAILURE() << d.format();
    ASSERT_EQ(library.groups.size(), 2u) << "the group and the group it uses, not the unused one";
    EXPECT_EQ(library.groups[0].name, "tinted");
    EXPECT_EQ(library.groups[0].category, "Mine");
    EXPECT_EQ(library.groups[1].name, "inner");
    EXPECT_EQ(library.groups[0].nodes[1].setting("file")->get<std::string>(), "brick.png") << "beside the library file";

    // The file keeping its copy: the same group, no warning.
    Graph same = r.graph;
    EXPECT_TRUE(addLibraryGroups(same, library).empty());
    // A graph that uses the library's copy instead generates the same shader.
    Graph fromLibrary = r.graph;
    fromLibrary.groups.clear();
    addLibraryGroups(fromLibrary, library);
    const codegen::Result own = codegen::generate(r.graph, NodeRegistry::builtin());
    const codegen::Result used = codegen::generate(fromLibrary, NodeRegistry::builtin());
    ASSERT_TRUE(own.ok() && used.ok());
    EXPECT_EQ(own.program.fragmentSource, used.program.fragmentSource);
    // Edited in the file afterwards: the file's wins, with the warning.
    Graph edited = r.graph;
    edited.findGroup("tinted")->inputs[0].defaultValue = Value::scalar(0.75);
    EXPECT_EQ(addLibraryGroups(edited, library).size(), 1u);

    // Saved again: the file is replaced. A file of that name that is not a group file is not.
    ASSERT_TRUE(saveGroupToLibrary(edited, "tinted", dir / "lib", &written, &error)) << error;
    EXPECT_NE(loadLibrary({dir / "lib"}).groups[0].inputs[0].defaultValue.v[0], 0.5);
    std::ofstream(dir / "lib" / "inner.json") << R"({"name": "inner", "outputs": []})";
    EXPECT_FALSE(saveGroupToLibrary(r.graph, "inner", dir / "lib", &written, &error));
    EXPECT_NE(error.find("not a library group file"), std::string::npos) << error;
    EXPECT_FALSE(saveGroupToLibrary(r.graph, "nope", dir / "lib", &written, &error));
    EXPECT_NE(error.find("\"nope\""), std::string::npos) << error;
    EXPECT_FALSE(saveGroupToLibrary(r.graph, "tinted", dir / "missing", &written, &error));
    EXPECT_NE(error.find("does not exist"), std::string::npos) << error;
    fs::remove_all(dir);
}

}  // namespace
