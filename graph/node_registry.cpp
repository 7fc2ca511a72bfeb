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
                                     std::vector<Diagnostic>& diagnostics, const NodeRegistry* below) {
    std::map<std::string, std::string> texts(files.begin(), files.end());
    NodeRegistry registry;
    registry.m_base = below;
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
        if (below && below->find(def->type)) {
            diagnostics.push_back({Severity::Error, "node definition \"" + def->type + "\" has the name of a built-in node type; rename it",
                                   "", "name", "/name", path});
            continue;
        }
        if (registry.findOwn(def->type)) {
            diagnostics.push_back({Severity::Error, "node definition \"" + def->type + "\" is defined twice; this one is ignored",
                                   "", "name", "/name", path});
            continue;
        }
        registry.m_definitions.push_back(std::move(*def));
        registry.m_byType[registry.m_definitions.back().type] = registry.m_definitions.size() - 1;
    }
    registry.index();
    return registry;
}

void NodeRegistry::index() {
    std::sort(m_definitions.begin(), m_definitions.end(), [](const NodeDefinition& a, const NodeDefinition& b) {
        return std::tie(a.category, a.type) < std::tie(b.category, b.type);
    });
    m_byType.clear();
    for (size_t i = 0; i < m_definitions.size(); ++i) m_byType[m_definitions[i].type] = i;
}

NodeRegistry NodeRegistry::layered(const NodeRegistry& base, std::vector<NodeDefinition> definitions) {
    NodeRegistry registry;
    registry.m_base = &base;
    registry.m_definitions = std::move(definitions);
    registry.index();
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

const NodeDefinition* NodeRegistry::findOwn(const std::string& type) const {
    auto it = m_byType.find(type);
    return it == m_byType.end() ? nullptr : &m_definitions[it->second];
}

const NodeDefinition* NodeRegistry::find(std::string_view type) const {
    auto it = m_byType.find(std::string(type));
    if (it != m_byType.end()) return &m_definitions[it->second];
    return m_base ? m_base->find(type) : nullptr;
}

NodeRegistry::NodeRegistry(NodeRegistry&& other) noexcept
    : m_base(other.m_base),
      m_definitions(std::move(other.m_definitions)), m_byType(std::move(other.m_byType)), m_fromCode(std::move(other.m_fromCode)) {}

NodeRegistry& NodeRegistry::operator=(NodeRegistry&& other) noexcept {
    m_base = other.m_base;
    m_definitions = std::move(other.m_definitions);
    m_byType = std::move(other.m_byType);
    m_fromCode = std::move(other.m_fromCode);
    return *this;
}

const NodeDefinition* NodeRegistry::resolve(const Node& node, std::string* error) const {
    auto byType = m_byType.find(node.type);  // not find(): its string_view would be copied into a key
    if (byType == m_byType.end() && m_base) return m_base->resolve(node, error);
    const NodeDefinition* base = byType == m_byType.end() ? nullptr : &m_definitions[byType->second];
    if (!base || !base->portsFromCode) return base;
    const Json* code = node.setting("code");
    const SettingDef* codeSetting = base->findSetting("code");
    const std::string text = code && code->is_string() ? code->get<std::string>()
                             : codeSetting                ? codeSetting->defaultValue
                                                          : "";
    const std::string key = node.type + std::string(1, '\0') + text;
    std::lock_guard<std::mutex> lock(m_codeMutex);
    auto it = m_fromCode.find(key);
    if (it == m_fromCode.end()) {
        auto def = std::make_unique<NodeDefinition>(*base);
        // Named by a hash of the code: deterministic, and equal code shares one function.
        uint32_t hash = 2166136261u;
        for (unsigned char c : text) hash = (hash ^ c) * 16777619u;
        char name[32];
        std::snprintf(name, sizeof name, "nd_%s_%08x", base->type.c_str(), hash);
        std::string why;
        if (!definePortsFromCode(text, name, *def, &why)) {
            def.reset();
            if (error) *error = why;
            return base;
        }
        it = m_fromCode.emplace(key, std::move(def)).first;
    }
    return it->second.get();
}

std::vector<const NodeDefinition*> NodeRegistry::everyDefinition() const {
    std::vector<const NodeDefinition*> out;
    for (const NodeRegistry* layer = this; layer; layer = layer->m_base)
        for (const auto& d : layer->m_definitions)
            if (find(d.type) == &d) out.push_back(&d);  // not one a layer above hides
    std::sort(out.begin(), out.end(), [](const NodeDefinition* a, const NodeDefinition* b) {
        return std::tie(a->category, a->type) < std::tie(b->category, b->type);
    });
    return out;
}

std::vector<std::string> NodeRegistry::typeNames() const {
    std::vector<std::string> names;
    for (const NodeRegistry* layer = this; layer; layer = layer->m_base)
        for (const auto& d : layer->m_definitions) names.push_back(d.type);
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    return names;
}

}  // namespace graph
