// The fuzzed pipeline and its oracles: no crash (the sanitizers watch), a refused input says why,
// load-save-load is stable, codegen agrees with validation, and glslang accepts what codegen emits.
#include "tests/fuzz/fuzz_pipeline.h"

#include <algorithm>

#include "codegen/codegen.h"
#include "codegen/glsl_check.h"
#include "graph/json_io.h"
#include "graph/node_registry.h"
#include "graph/validate.h"

namespace fuzzing {

namespace {

std::string firstMessage(const std::vector<graph::Diagnostic>& diagnostics) {
    for (const auto& d : diagnostics)
        if (d.severity == graph::Severity::Error) return d.format();
    return "(none)";
}

// A custom node's code is the user's own GLSL: glslang may rightly refuse it.
bool hasUserCode(const graph::Graph& g) {
    return std::any_of(g.nodes.begin(), g.nodes.end(),
                       [](const graph::Node& n) { return n.setting("code") || n.type == "custom"; });
}

uint32_t hash(std::string_view bytes) {
    uint32_t h = 2166136261u;
    for (unsigned char c : bytes) h = (h ^ c) * 16777619u;
    return h;
}

}  // namespace

Outcome runPipeline(std::string_view bytes, Glslang glslang) {
    Outcome out;
    const graph::NodeRegistry& registry = graph::NodeRegistry::builtin();
    const std::filesystem::path base = std::filesystem::path(SHADEGRAPH_SOURCE_DIR) / "examples";
    auto violation = [&](const std::string& what) { out.violations.push_back(what); };

    graph::LoadResult loaded = graph::parseGraph(bytes, "fuzz.json", base);
    if (!loaded.ok()) {
        out.diagnostics = std::move(loaded.diagnostics);
        return out;
    }
    out.loaded = true;
    const graph::Graph& g = loaded.graph;

    // Load-then-save is lossless: the saved text loads back and saves to the same bytes.
    const std::string saved = graph::serializeGraph(g);
    graph::LoadResult again = graph::parseGraph(saved, "saved.json", base);
    if (!again.ok())
        violation("the saved graph does not load: " + firstMessage(again.diagnostics) + "\n" + saved);
    else if (graph::serializeGraph(again.graph) != saved)
        violation("load-save-load changes the file:\n" + saved);

    graph::GraphTyping typing;
    std::vector<graph::Diagnostic> problems = graph::validateGraph(g, registry, &typing, /*checkFiles=*/false);
    const bool valid = !graph::hasErrors(problems);
    if (valid && typing.typedCount() != g.nodes.size()) violation("a valid graph with untyped nodes");
    (void)graph::validateGraph(g, registry, nullptr, /*checkFiles=*/true);

    codegen::Result generated = codegen::generate(g, registry);
    if (generated.ok() != valid)
        violation(valid ? "validation passes but codegen fails: " + firstMessage(generated.diagnostics)
                        : "validation fails but codegen succeeds: " + firstMessage(problems));
    if (!generated.ok()) {
        out.diagnostics = generated.diagnostics.empty() ? problems : std::move(generated.diagnostics);
        if (!graph::hasErrors(out.diagnostics)) violation("codegen failed without an error");
        return out;
    }
    out.generated = true;
    codegen::Result repeat = codegen::generate(g, registry);
    if (repeat.program.fragmentSource != generated.program.fragmentSource ||
        repeat.program.vertexSource != generated.program.vertexSource)
        violation("codegen is not deterministic");

    // Per-node previews (the graph cut at a node output) of the first few nodes.
    for (size_t i = 0; i < g.nodes.size() && i < 4; ++i) {
        const graph::NodeDefinition* def = registry.resolve(g.nodes[i]);
        if (!def || def->outputs.empty()) continue;
        codegen::Options options;
        options.root = graph::Link{g.nodes[i].id, def->outputs.front().name};
        options.initializeUniforms = (i % 2) == 0;
        codegen::Result preview = codegen::generate(g, registry, options);
        if (!preview.ok())
            violation("the preview of a node of a valid graph fails: " + firstMessage(preview.diagnostics));
    }

    const bool runGlslang = glslang == Glslang::Always || (glslang == Glslang::Sometimes && hash(bytes) % 8 == 0);
    if (runGlslang) {
        out.checkedWithGlslang = true;
        std::vector<graph::Diagnostic> rejected = codegen::checkWithGlslang(generated.program, g);
        if (!rejected.empty() && !hasUserCode(g))
            violation("glslang rejects the generated shader: " + firstMessage(rejected) + "\n" +
                      generated.program.fragmentSource + generated.program.vertexSource);
    }
    return out;
}

}  // namespace fuzzing
