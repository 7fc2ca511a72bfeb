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
#include "graph/value_type.h"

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
    std::string frame;  // the id of the frame that holds it; "" for none (format version 2)
    bool mute = false;  // passes an input of each output's type through, no code (version 2)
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

// A labelled, coloured box on the canvas that holds nodes (their `frame`); it changes no shader.
struct Frame {
    std::string id;
    std::string label;
    Vec3d color{0.3, 0.3, 0.3};
    std::array<double, 2> pos{0.0, 0.0};
    std::array<double, 2> size{200.0, 100.0};
    bool operator==(const Frame& o) const {
        return id == o.id && label == o.label && color == o.color && pos == o.pos && size == o.size;
    }
};

// The node type that only routes a link: one input "in", one output "out" of its type (version 2).
constexpr const char* kRerouteType = "reroute";

// One socket of a group's interface: an input of its instances (with the default and UI range an
// unconnected one takes) or an output. Interface types are fixed: a group is a function of them.
struct GroupPort {
    std::string name;
    ValueType type = ValueType::Float;
    Value defaultValue;  // inputs: the value of an instance's unconnected input
    std::optional<double> min, max;  // UI range for sliders
    bool isColor = false;
    std::string doc;
    bool operator==(const GroupPort& o) const {
        return name == o.name && type == o.type && defaultValue == o.defaultValue && min == o.min && max == o.max &&
               isColor == o.isColor && doc == o.doc;
    }
};

// The node types of a group's boundary, inside its nodes: group_input's outputs are the
// interface's inputs, group_output's inputs its outputs (format version 2).
constexpr const char* kGroupInputType = "group_input";
constexpr const char* kGroupOutputType = "group_output";

// A node group (format version 2): an interface and the nodes behind it. An instance is a node
// whose type is the group's name; every instance shares this one definition.
struct Group {
    std::string name;
    std::string category;
    std::string doc;
    std::vector<GroupPort> inputs;
    std::vector<GroupPort> outputs;
    std::vector<Node> nodes;
    // The library file it came from (graph/library.h), "" for the graph's own: a library group is
    // the graph's to use but not to save.
    std::string library;
};

struct Graph {
    std::string name;
    Shading shading = Shading::Fragment;
    Preview preview;
    std::vector<Node> nodes;
    std::vector<Frame> frames;
    std::vector<Group> groups;  // in file order
    std::filesystem::path baseDir;  // folder that relative file paths are resolved against

    Node* find(const std::string& id);
    const Node* find(const std::string& id) const;
    int indexOf(const std::string& id) const;  // -1 if absent
    // An id not used yet, "base", "base_2", "base_3", ...
    std::string uniqueId(const std::string& base) const;
    const Frame* findFrame(const std::string& id) const;
    const Group* findGroup(const std::string& name) const;
    Group* findGroup(const std::string& name);
};

// The oldest file format version that can hold the graph: 1 unless it uses a version 2 feature
// (a group, a frame, a muted node, a reroute), so that untouched version 1 files stay version 1. What the
// first such feature is goes to *feature.
int formatVersionNeeded(const Graph& graph, std::string* feature = nullptr);

}  // namespace graph
