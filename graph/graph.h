// The graph model: nodes with constant or linked inputs, settings, positions, and the preview scene.
// This is the only truth about a document; the editor and codegen read it, edit commands change it.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "graph/preview.h"

namespace graph {

using Json = nlohmann::ordered_json;

// A constant: 1 to 4 numbers (float, vec2, vec3, vec4 by count).
struct Value {
    int size = 1;
    std::array<double, 4> v{};

    static Value scalar(double x) { return Value{1, {x, 0, 0, 0}}; }
    static Value vec(std::initializer_list<double> xs);
    bool operator==(const Value& o) const;
    bool operator!=(const Value& o) const { return !(*this == o); }
};

// A link to another node's output, written "node.output" in files.
struct Link {
    std::string node;
    std::string output;
    bool operator==(const Link& o) const { return node == o.node && output == o.output; }
};

using InputValue = std::variant<Value, Link>;

inline const Link* asLink(const InputValue& v) { return std::get_if<Link>(&v); }
inline const Value* asConstant(const InputValue& v) { return std::get_if<Value>(&v); }

// Splits "node.output" at the last dot; nothing if there is no dot.
std::optional<Link> parseLinkText(const std::string& text);

struct Node {
    std::string id;
    std::string type;
    std::array<double, 2> pos{0.0, 0.0};
    // Only inputs set explicitly; the rest take their definition's default. File order is kept.
    std::vector<std::pair<std::string, InputValue>> inputs;
    std::vector<std::pair<std::string, Json>> settings;

    const InputValue* input(const std::string& name) const;
    void setInput(const std::string& name, InputValue value);
    bool clearInput(const std::string& name);
    const Json* setting(const std::string& name) const;
    void setSetting(const std::string& name, Json value);
    bool clearSetting(const std::string& name);
};

enum class Shading { Fragment, Vertex };

struct Graph {
    std::string name;
    Shading shading = Shading::Fragment;
    Preview preview;
    std::vector<Node> nodes;
    std::filesystem::path baseDir;  // folder that relative file paths are resolved against

    Node* find(const std::string& id);
    const Node* find(const std::string& id) const;
    int indexOf(const std::string& id) const;  // -1 if absent
    // An id not used yet, "base", "base_2", "base_3", ...
    std::string uniqueId(const std::string& base) const;
};

}  // namespace graph
