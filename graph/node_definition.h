// Node definitions: the data (ports, defaults, settings, GLSL) that describe one node type.
// They are read from shaders/nodes/<type>.json beside <type>.glsl; no node type has C++ of its own.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "graph/diagnostic.h"
#include "graph/graph.h"
#include "graph/value_type.h"

namespace graph {

// A port's declared type: fixed, generic ("T": follows the inputs, a float broadcasts) or
// named by a setting ("$type": the setting's value, e.g. constant's vec3).
struct PortType {
    enum class Kind { Fixed, Generic, FromSetting } kind = Kind::Fixed;
    ValueType fixed = ValueType::Float;
    std::string setting;

    std::string describe() const;  // "vec3", "T", "$type"
};

// What a shading-context default means: the GLSL the generator substitutes and its type.
struct ContextValue {
    std::string name;  // "texcoord", "normal", ...
    std::string glsl;  // "sg_texcoord"
    ValueType type;
};
const std::vector<ContextValue>& contextValues();
const ContextValue* findContextValue(const std::string& name);

struct InputDef {
    std::string name;
    PortType type;
    Value defaultValue;           // used when the input is absent and there is no context default
    std::string contextDefault;   // e.g. "texcoord": the input defaults to that context value
    std::optional<double> min, max;  // UI range for sliders
    bool isColor = false;         // UI: a colour picker
    std::string doc;
    // A function input: the subgraph feeding it is compiled as a GLSL function of the texture
    // coordinate, evaluated at each of `samples` (expressions over {{@texcoord}} and the other
    // inputs); the node's function receives one argument per sample, in order (e.g. bump's
    // height at offset coordinates, for its central differences).
    std::vector<std::string> samples;
    bool isFunction() const { return !samples.empty(); }
};

struct OutputDef {
    std::string name;
    PortType type;
    std::string expr;                   // GLSL template with {{input}}, {{sampler}}, {{@context}}
    // The output is this input passed on, with no code of its own (the reroute node): the code
    // generator names the input's value wherever the output is read.
    std::string alias;
    std::optional<ValueType> exprType;  // the expression's own type if it differs from `type`
    int glslVersion = 0;                // minimum version when this output is used
    std::vector<std::string> uses;      // shaders/lib modules needed when it is used
    std::string doc;
};

struct SettingDef {
    std::string name;
    enum class Kind { Enum, File, String } kind = Kind::Enum;
    std::vector<std::string> values;  // Enum
    std::string defaultValue;
    std::string doc;
};

struct NodeDefinition {
    std::string type;
    std::string category;
    std::string doc;
    std::string function;  // GLSL function taking the inputs then `out` outputs; "" if all outputs are exprs
    std::string glsl;      // the node's .glsl file: its functions, emitted once per shader
    std::vector<InputDef> inputs;
    std::vector<OutputDef> outputs;
    std::vector<SettingDef> settings;
    std::vector<std::string> samplers;  // sampler2D uniforms the node needs, named in exprs as {{name}}
    std::vector<std::string> uses;      // shaders/lib modules the node's GLSL needs
    int glslVersion = 330;
    bool isOutput = false;  // the graph's root: exactly one per graph
    // The ports come from the GLSL function in the node's `code` setting (the custom node):
    // in-parameters are inputs, out-parameters outputs. NodeRegistry::resolve() builds them.
    bool portsFromCode = false;
    // A node group's type (graph/groups.h): an instance of the group named `type`, or inside a
    // group the boundary nodes group_input and group_output.
    enum class GroupRole { None, Instance, Input, Output } groupRole = GroupRole::None;

    const InputDef* findInput(const std::string& name) const;
    const OutputDef* findOutput(const std::string& name) const;
    const SettingDef* findSetting(const std::string& name) const;
    int inputIndex(const std::string& name) const;
    int outputIndex(const std::string& name) const;
};

// Parses one definition; `glsl` is the text of its .glsl file ("" if none).
std::optional<NodeDefinition> parseNodeDefinition(const std::string& jsonText, const std::string& glsl,
                                                  const std::string& file,
                                                  std::vector<Diagnostic>& diagnostics);

// A user's GLSL function read as ports: `void name(float a, vec3 b, out vec3 c) { ... }`.
// On success `def` gets inputs, outputs, `function` and `glsl` (renamed to `functionName`).
bool definePortsFromCode(const std::string& code, const std::string& functionName, NodeDefinition& def,
                         std::string* error);

// The definition as the machine-readable catalogue prints it.
Json definitionToJson(const NodeDefinition& def);

}  // namespace graph
