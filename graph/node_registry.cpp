// The node catalogue: definitions read from shaders/nodes/<type>.json and <type>.glsl.
#include "graph/node_registry.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "shaders/embedded.h"

namespace graph {

static bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

NodeRegistry NodeRegistry::fromFiles(const std::vector<std::pair<std::string, std::string>>& files,
                                     std::vector<Diagnostic>& diagnostics) {
    std::map<std::string, std::string> texts(files.begin(), files.end());
    NodeRegistry registry;
    for (const auto& [path, text] : texts) {
        if (!endsWith(path, ".json")) continue;
        const std::string stem = path.substr(0, path.size() - 5);
        auto glsl = texts.find(stem + ".glsl");
        auto def = parseNodeDefinition(text, glsl == texts.end() ? "" : glsl->second, path, diagnostics);
        if (!def) continue;
        const std::string base = stem.substr(stem.find_last_of('/') + 1);
        if (def->type != base) {
            diagnostics.push_back({Severity::Error, "node definition \"" + def->type + "\" must live in " +
                                                        def->type + ".json", "", "name", "/name", path});
            continue;
        }
        registry.m_definitions.push_back(std::move(*def));
    }
    std::sort(registry.m_definitions.begin(), registry.m_definitions.end(),
              [](const NodeDefinition& a, const NodeDefinition& b) {
                  return std::tie(a.category, a.type) < std::tie(b.category, b.type);
              });
    for (size_t i = 0; i < registry.m_definitions.size(); ++i) registry.m_byType[registry.m_definitions[i].type] = i;
    return registry;
}

const NodeRegistry& NodeRegistry::builtin() {
    static const NodeRegistry registry = [] {
        std::vector<std::pair<std::string, std::string>> files;
        for (const auto& f : shaders::embeddedFiles())
            if (f.path.rfind("nodes/", 0) == 0) files.emplace_back(std::string(f.path), std::string(f.text));
        std::vector<Diagnostic> diagnostics;
        NodeRegistry r = fromFiles(files, diagnostics);
        if (!diagnostics.empty()) {
            for (const auto& d : diagnostics) std::fprintf(stderr, "%s\n", d.format().c_str());
            std::fprintf(stderr, "shadegraph: the built-in node definitions are broken (a bug; fix shaders/nodes/)\n");
            std::abort();
        }
        return r;
    }();
    return registry;
}

const NodeDefinition* NodeRegistry::find(std::string_view type) const {
    auto it = m_byType.find(std::string(type));
    return it == m_byType.end() ? nullptr : &m_definitions[it->second];
}

std::vector<std::string> NodeRegistry::typeNames() const {
    std::vector<std::string> names;
    for (const auto& d : m_definitions) names.push_back(d.type);
    std::sort(names.begin(), names.end());
    return names;
}

}  // namespace graph
