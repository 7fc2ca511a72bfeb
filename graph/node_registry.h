// The catalogue of node types, in one place, loaded from the embedded shaders/nodes/ files.
#pragma once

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
    static NodeRegistry fromFiles(const std::vector<std::pair<std::string, std::string>>& files,
                                  std::vector<Diagnostic>& diagnostics);

    const NodeDefinition* find(std::string_view type) const;
    const std::vector<NodeDefinition>& all() const { return m_definitions; }  // sorted by category, type
    std::vector<std::string> typeNames() const;

private:
    std::vector<NodeDefinition> m_definitions;
    std::unordered_map<std::string, size_t> m_byType;
};

}  // namespace graph
