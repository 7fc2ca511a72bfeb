// `shadegraph compile`, `validate` and `nodes`: the commands that need no GL.
#include <cstdio>
#include <fstream>
#include <iterator>
#include <iostream>

#include "cli/commands.h"
#include "cli/libraries.h"
#include "codegen/codegen.h"
#include "codegen/glsl_check.h"
#include "graph/groups.h"
#include "graph/library.h"
#include "graph/json_io.h"
#include "graph/json_locate.h"
#include "graph/node_registry.h"
#include "graph/validate.h"

namespace cli {

namespace {

void printDiagnostics(const std::vector<graph::Diagnostic>& diagnostics, const std::string& file) {
    for (auto d : diagnostics) {
        if (d.file.empty()) d.file = file;
        std::fprintf(stderr, "%s\n", d.format().c_str());
    }
}

}  // namespace

int runCompile(const CompileArgs& args) {
    const graph::NodeRegistry& registry = libraries().types();
    graph::LoadResult loaded = loadGraph(args.graph);
    if (!loaded.ok()) {
        printDiagnostics(loaded.diagnostics, args.graph);
        return kInvalid;
    }
    codegen::Options options;
    if (!args.node.empty()) {
        graph::Node* n = loaded.graph.find(args.node);
        auto link = graph::parseLinkText(args.node);
        if (n) {
            const auto types = graph::registryWithGroups(loaded.graph, registry);  // the instances' types
            const graph::NodeDefinition* def = types->resolve(*n);
            if (!def || def->outputs.empty()) {
                std::fprintf(stderr, "%s: error: node \"%s\" has no output to compile\n", args.graph.c_str(), args.node.c_str());
                return kInvalid;
            }
            options.root = graph::Link{n->id, def->outputs[0].name};
        } else if (link) {
            options.root = link;
        } else {
            std::fprintf(stderr, "%s: error: no node \"%s\"\n", args.graph.c_str(), args.node.c_str());
            return kInvalid;
        }
    }
    codegen::Result result = codegen::generate(loaded.graph, registry, options);
    if (result.ok()) {
        auto glslang = codegen::checkWithGlslang(result.program, loaded.graph);
        result.diagnostics.insert(result.diagnostics.end(), glslang.begin(), glslang.end());
    }
    printDiagnostics(result.diagnostics, args.graph);
    if (!result.ok()) return kInvalid;
    codegen::Stage stage = result.program.graphStage;
    if (args.stage == "vertex") stage = codegen::Stage::Vertex;
    if (args.stage == "fragment") stage = codegen::Stage::Fragment;
    const std::string& source = stage == codegen::Stage::Vertex ? result.program.vertexSource : result.program.fragmentSource;
    if (args.output.empty()) {
        std::fwrite(source.data(), 1, source.size(), stdout);
        return kOk;
    }
    std::string error;
    if (!graph::writeFileAtomically(args.output, source, &error)) {
        std::fprintf(stderr, "error: %s\n", error.c_str());
        return kSystem;
    }
    return kOk;
}

int runValidate(const std::vector<std::string>& graphs) {
    const graph::NodeRegistry& registry = libraries().types();
    int invalid = 0;
    for (const auto& file : graphs) {
        graph::LoadResult loaded = loadGraph(file);
        std::vector<graph::Diagnostic> diagnostics = loaded.diagnostics;
        if (loaded.ok()) {
            diagnostics.clear();
            for (const graph::Diagnostic& d : loaded.diagnostics)  // the library's notes
                if (d.severity == graph::Severity::Warning) diagnostics.push_back(d);
            for (graph::Diagnostic& d : validateWithLibraries(loaded.graph)) diagnostics.push_back(std::move(d));
            std::ifstream in(file, std::ios::binary);
            graph::addLineNumbers(diagnostics, std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()));
        }
        if (!graph::hasErrors(diagnostics)) {  // the reference compiler has the last word (custom code)
            codegen::Result generated = codegen::generate(loaded.graph, registry);
            diagnostics = generated.diagnostics;
            if (generated.ok()) diagnostics = codegen::checkWithGlslang(generated.program, loaded.graph);
        }
        printDiagnostics(diagnostics, file);
        if (graph::hasErrors(diagnostics)) {
            ++invalid;
            size_t errors = 0;
            for (const auto& d : diagnostics) errors += d.severity == graph::Severity::Error;
            std::fprintf(stderr, "%s: %zu problem%s\n", file.c_str(), errors, errors == 1 ? "" : "s");
        } else {
            std::printf("%s: ok\n", file.c_str());
        }
    }
    return invalid ? kInvalid : kOk;
}

int runFormat(const std::vector<std::string>& graphs, bool check) {
    int status = kOk;
    for (const auto& file : graphs) {
        graph::LoadResult loaded = graph::loadGraphFile(file);
        if (!loaded.ok()) {
            printDiagnostics(loaded.diagnostics, file);
            status = kInvalid;
            continue;
        }
        const std::string text = graph::serializeGraph(loaded.graph);
        std::ifstream in(file, std::ios::binary);
        const std::string old((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        if (old == text) continue;
        if (check) {
            std::printf("%s: not in canonical form\n", file.c_str());
            status = kInvalid;
            continue;
        }
        // A read-only graph is the user's choice: say so and go on with the others.
        if (graph::isReadOnlyFile(file)) {
            std::fprintf(stderr, "%s: error: the file is read-only, not reformatted (chmod u+w it first)\n", file.c_str());
            status = kInvalid;
            continue;
        }
        std::string error;
        if (!graph::writeFileAtomically(file, text, &error)) {
            std::fprintf(stderr, "error: %s\n", error.c_str());
            return kSystem;
        }
        std::printf("%s: formatted\n", file.c_str());
    }
    return status;
}

int runNodes(bool json) {
    // The built-in types, the libraries' node definitions and their groups, each with its source.
    graph::Graph withGroups;
    graph::addLibraryGroups(withGroups, libraries());
    const auto types = graph::registryWithGroups(withGroups, libraries().types());
    auto source = [&](const graph::NodeDefinition& def) -> std::string {
        if (const graph::Group* g = withGroups.findGroup(def.type); g && def.groupRole == graph::NodeDefinition::GroupRole::Instance)
            return g->library;
        for (const auto& [type, file] : libraries().nodeFiles)
            if (type == def.type) return file;
        return "";
    };
    if (json) {
        graph::Json all = graph::Json::array();
        for (const graph::NodeDefinition* def : types->everyDefinition()) {
            graph::Json entry = graph::definitionToJson(*def);
            if (const std::string from = source(*def); !from.empty()) entry["library"] = from;
            if (def->groupRole == graph::NodeDefinition::GroupRole::Instance) entry["group"] = true;
            all.push_back(entry);
        }
        std::cout << graph::Json{{"format", "shadegraph-nodes"}, {"version", 1}, {"nodes", all}}.dump(2) << "\n";
        return kOk;
    }
    std::string category;
    for (const graph::NodeDefinition* each : types->everyDefinition()) {
        const graph::NodeDefinition& def = *each;
        if (def.category != category) {
            category = def.category;
            std::cout << (category.empty() ? "" : "\n") << category << "\n";
        }
        const std::string from = source(def);
        std::cout << "  " << def.type << " - " << def.doc << (from.empty() ? "" : "  [" + std::string(def.groupRole == graph::NodeDefinition::GroupRole::Instance ? "group" : "node") + " from " + from + "]") << "\n";
        for (const auto& in : def.inputs) {
            std::cout << "      in  " << in.name << ": " << in.type.describe() << " = ";
            if (!in.contextDefault.empty()) {
                std::cout << "@" << in.contextDefault;
            } else {
                for (int k = 0; k < in.defaultValue.size; ++k)
                    std::cout << (k ? ", " : "") << in.defaultValue.v[k];
            }
            std::cout << (in.doc.empty() ? "" : "  - " + in.doc) << "\n";
        }
        for (const auto& s : def.settings) {
            std::cout << "      set " << s.name << " = \"" << s.defaultValue << "\"";
            if (!s.values.empty()) {
                std::cout << " (";
                for (size_t k = 0; k < s.values.size(); ++k) std::cout << (k ? " | " : "") << s.values[k];
                std::cout << ")";
            }
            std::cout << (s.doc.empty() ? "" : "  - " + s.doc) << "\n";
        }
        for (const auto& out : def.outputs)
            std::cout << "      out " << out.name << ": " << out.type.describe() << (out.doc.empty() ? "" : "  - " + out.doc) << "\n";
    }
    return kOk;
}

}  // namespace cli
