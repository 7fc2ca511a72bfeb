// Thumbnail programs and keys.
#include "editor/thumbnail_plan.h"

#include <cstdio>
#include <optional>
#include <unordered_map>
#include <utility>

#include "codegen/codegen.h"
#include "codegen/program.h"
#include "graph/fnv1a.h"
#include "graph/json_io.h"

namespace editor {

namespace {

// Whether a node's own code reads the time (codegen::readsTime on its GLSL), or a context
// default or sample does. Each definition and group is looked at once per call of upstreamHashes.
class TimeReaders {
public:
    TimeReaders(const graph::Graph& graph, const graph::NodeRegistry& registry) : m_graph(graph), m_registry(registry) {}

    bool reads(const graph::Node& node, int depth = 0) {
        if (const graph::Group* group = m_graph.findGroup(node.type)) {
            auto known = m_groups.find(group->name);
            if (known != m_groups.end()) return known->second;
            if (depth > 16) return false;  // nested past any sane graph (a cycle of groups is invalid anyway)
            bool found = false;
            for (const graph::Node& inner : group->nodes) found = found || reads(inner, depth + 1);
            m_groups.emplace(group->name, found);
            return found;
        }
        if (const graph::Json* code = node.setting("code"); code && code->is_string() && codegen::readsTime(code->get<std::string>()))
            return true;
        const graph::NodeDefinition* def = m_registry.resolve(node);
        if (!def) return false;
        auto known = m_known.find(def);
        if (known != m_known.end()) return known->second;
        bool found = codegen::readsTime(def->glsl) || codegen::readsTime(def->function);
        for (const graph::OutputDef& output : def->outputs) found = found || output.expr.find("{{@time}}") != std::string::npos;
        for (const graph::InputDef& input : def->inputs) {  // an input defaulting to the time, or sampled at it
            found = found || input.contextDefault == "time";
            for (const std::string& sample : input.samples) found = found || sample.find("{{@time}}") != std::string::npos;
        }
        m_known.emplace(def, found);
        return found;
    }

private:
    const graph::Graph& m_graph;
    const graph::NodeRegistry& m_registry;
    std::unordered_map<const graph::NodeDefinition*, bool> m_known;
    std::unordered_map<std::string, bool> m_groups;  // by group name
};

// The scene in text form: a light or mesh change redraws every thumbnail.
std::string sceneKey(const graph::Graph& graph) {
    graph::Graph scene;
    scene.preview = graph.preview;
    scene.shading = graph.shading;
    return graph::serializeGraph(scene);
}

std::string hex(unsigned long long x) {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", x);
    return text;
}

}  // namespace

std::vector<unsigned long long> upstreamHashes(const graph::Graph& graph, const graph::NodeRegistry* registry, double time) {
    const size_t n = graph.nodes.size();
    std::optional<TimeReaders> timeReaders;
    if (registry) timeReaders.emplace(graph, *registry);
    std::unordered_map<std::string, size_t> index;
    index.reserve(n);
    for (size_t i = 0; i < n; ++i) index.emplace(graph.nodes[i].id, i);
    enum : unsigned char { Unseen, Open, Done };
    std::vector<unsigned char> state(n, Unseen);
    std::vector<unsigned long long> hashes(n, 0);
    // Iterative post-order: a node is hashed once all its sources are. A cycle (an invalid graph)
    // hashes the link that closes it by name alone.
    auto sourceOf = [&](const graph::InputValue& value) -> const size_t* {
        const graph::Link* link = graph::asLink(value);
        if (!link) return nullptr;
        auto found = index.find(link->node);
        return found == index.end() ? nullptr : &found->second;
    };
    // An instance's picture depends on its group's nodes too: on every group's text, for simplicity
    // (a group edit redraws the instances of all groups).
    unsigned long long groups = 0;
    if (!graph.groups.empty()) {
        graph::Graph definitions;
        definitions.groups = graph.groups;
        groups = graph::Fnv1a().add(graph::serializeGraph(definitions)).value();
    }
    std::vector<size_t> stack;
    for (size_t start = 0; start < n; ++start) {
        if (state[start] != Unseen) continue;
        stack.push_back(start);
        while (!stack.empty()) {
            const size_t i = stack.back();
            const graph::Node& node = graph.nodes[i];
            if (state[i] == Unseen) {
                state[i] = Open;
                for (const auto& [name, value] : node.inputs)
                    if (const size_t* src = sourceOf(value); src && state[*src] == Unseen) stack.push_back(*src);
                continue;
            }
            stack.pop_back();
            if (state[i] == Done) continue;
            state[i] = Done;
            graph::Fnv1a h;
            h.add(node.type).add("\n").addBytesOf(node.mute);
            if (graph.findGroup(node.type)) h.addBytesOf(groups);
            if (timeReaders && timeReaders->reads(node)) h.add("\ntime=").addBytesOf(time);
            for (const auto& [name, value] : node.inputs) {
                h.add("\n").add(name).add("=");
                if (const graph::Value* constant = graph::asConstant(value)) {
                    h.addBytesOf(constant->size);
                    for (int c = 0; c < constant->size; ++c) h.addBytesOf(constant->v[static_cast<size_t>(c)]);
                } else {
                    const graph::Link& link = *graph::asLink(value);
                    const size_t* src = sourceOf(value);
                    if (src && state[*src] == Done) h.addBytesOf(hashes[*src]);
                    else h.add(link.node);  // missing, or closing a cycle
                    h.add(".").add(link.output);
                }
            }
            for (const auto& [name, value] : node.settings) h.add("\n").add(name).add("=").add(value.dump());
            hashes[i] = h.value();
        }
    }
    return hashes;
}

std::vector<graph::Link> thumbnailRoots(const graph::Graph& graph, const graph::NodeRegistry& registry) {
    std::vector<graph::Link> roots;
    for (const graph::Node& node : graph.nodes)
        if (const graph::NodeDefinition* def = registry.resolve(node); def && !def->outputs.empty())
            roots.push_back(graph::Link{node.id, def->outputs.front().name});
    if (roots.size() > kMaxThumbnailRoots) roots.clear();
    return roots;
}

std::vector<ThumbnailItem> thumbnailKeys(const graph::Graph& graph, const graph::NodeRegistry& registry,
                                         const std::vector<std::string>& nodes, double time) {
    const std::vector<unsigned long long> hashes = upstreamHashes(graph, &registry, time);
    std::unordered_map<std::string, size_t> index;
    for (size_t i = 0; i < graph.nodes.size(); ++i) index.emplace(graph.nodes[i].id, i);
    const std::string scene = sceneKey(graph);
    std::vector<ThumbnailItem> items;
    for (const std::string& id : nodes) {
        auto at = index.find(id);
        if (at == index.end()) continue;
        const graph::NodeDefinition* def = registry.resolve(graph.nodes[at->second]);
        if (!def || def->outputs.empty()) continue;
        ThumbnailItem item;
        item.node = id;
        item.key = hex(hashes[at->second]) + scene;
        items.push_back(std::move(item));
    }
    return items;
}

ThumbnailPlan planThumbnails(const graph::Graph& graph, const graph::NodeRegistry& registry,
                             std::vector<ThumbnailItem> items, const codegen::Program* preview) {
    ThumbnailPlan plan;
    if (preview && !preview->previewRoots.empty()) {
        std::unordered_map<std::string, int> rootIndex;
        for (size_t k = 0; k < preview->previewRoots.size(); ++k) rootIndex.emplace(preview->previewRoots[k], static_cast<int>(k));
        for (ThumbnailItem& item : items) {
            auto root = rootIndex.find(item.node);
            if (root == rootIndex.end()) {  // not a root of this program (not a node with an output)
                plan.failed.push_back(item.node);
                continue;
            }
            item.program = 0;
            item.root = root->second;
            plan.items.push_back(std::move(item));
        }
        plan.programs.push_back(*preview);
        plan.shared = true;
        return plan;
    }
    for (ThumbnailItem& item : items) {
        const graph::Node* node = graph.find(item.node);
        const graph::NodeDefinition* def = node ? registry.resolve(*node) : nullptr;
        codegen::Options options;
        if (def && !def->outputs.empty()) options.root = graph::Link{item.node, def->outputs.front().name};
        options.initializeUniforms = false;
        codegen::Result result = options.root ? codegen::generate(graph, registry, options) : codegen::Result{};
        if (!options.root || !result.ok()) {
            plan.failed.push_back(item.node);
            continue;
        }
        item.program = plan.programs.size();
        plan.programs.push_back(std::move(result.program));
        plan.items.push_back(std::move(item));
    }
    return plan;
}

}  // namespace editor
