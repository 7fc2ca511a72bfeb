// The catalogue of node types, in one place, loaded from the embedded shaders/nodes/ files.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "graph/node_definition.h"

namespace graph {

class NodeRegistry {
public:
    // The built-in catalogue. A broken built-in definition is a bug: it aborts with the message.
    static const NodeRegistry& builtin();

    // Builds a registry from (path, text) pairs of *.json and *.glsl files; problems go to `diagnostics`.
    // With `base`, the result is layered over it (see layered()) and refuses a type `base` has.
    static NodeRegistry fromFiles(const std::vector<std::pair<std::string, std::string>>& files,
                                  std::vector<Diagnostic>& diagnostics, const NodeRegistry* base = nullptr);

    // `definitions` over `base` (which must outlive the result): a type is looked up here first,
    // then in `base`. How a graph's groups become node types (graph/groups.h).
    static NodeRegistry layered(const NodeRegistry& base, std::vector<NodeDefinition> definitions);

    const NodeDefinition* find(std::string_view type) const;
    const NodeRegistry* base() const { return m_base; }  // the layer below; null for the bottom one
    // Every layer's definitions, sorted by category, type (what the palette and `nodes` list).
    std::vector<const NodeDefinition*> everyDefinition() const;

    // The definition that applies to `node`: its type's, or for a type whose ports come from
    // code (custom) one built from the node's `code` setting, cached by code. If that code cannot
    // be read, the type's definition (no ports) and the reason in *error.
    const NodeDefinition* resolve(const Node& node, std::string* error = nullptr) const;
    // This layer's definitions, sorted by category, type (a layered registry's base has its own).
    const std::vector<NodeDefinition>& all() const { return m_definitions; }
    std::vector<std::string> typeNames() const;  // every layer's, sorted

    NodeRegistry() = default;
    NodeRegistry(NodeRegistry&& other) noexcept;
    NodeRegistry& operator=(NodeRegistry&& other) noexcept;

private:
    void index();  // sorts the definitions and maps their types
    const NodeDefinition* findOwn(const std::string& type) const;  // this layer's only

    const NodeRegistry* m_base = nullptr;
    std::vector<NodeDefinition> m_definitions;
    std::unordered_map<std::string, size_t> m_byType;
    mutable std::mutex m_codeMutex;
    mutable std::map<std::string, std::unique_ptr<NodeDefinition>> m_fromCode;  // "type\0code" -> definition
};

}  // namespace graph
