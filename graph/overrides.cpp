// Parsing and applying command-line overrides.
#include "graph/overrides.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "graph/groups.h"
#include "graph/validate.h"

namespace graph {

namespace {

std::string joinedNames(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
}

// "1,0.5,0" -> its numbers; nothing if a part is not a finite number within a 32-bit float.
std::optional<std::vector<double>> numbers(const std::string& text) {
    std::vector<double> out;
    size_t start = 0;
    while (start <= text.size()) {
        const size_t comma = text.find(',', start);
        const std::string part = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(part.c_str(), &end);
        if (part.empty() || end != part.c_str() + part.size() || errno != 0 || !std::isfinite(v) ||
            std::fabs(v) > std::numeric_limits<float>::max())
            return std::nullopt;
        out.push_back(v);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return out;
}

}  // namespace

std::optional<Override> parseOverride(const std::string& argument, std::string* error) {
    const size_t equals = argument.find('=');
    const size_t dot = equals == std::string::npos ? std::string::npos : argument.rfind('.', equals);
    if (equals == std::string::npos || dot == std::string::npos || dot == 0 || dot + 1 == equals) {
        if (error) *error = "--set " + argument + ": expected node.input=value (e.g. shade.kd=1,0.5,0 or n.scale=40)";
        return std::nullopt;
    }
    return Override{argument.substr(0, dot), argument.substr(dot + 1, equals - dot - 1), argument.substr(equals + 1),
                    argument};
}

std::vector<Diagnostic> applyOverrides(Graph& graph, const NodeRegistry& registry,
                                       const std::vector<Override>& overrides) {
    std::vector<Diagnostic> out;
    auto fail = [&](const Override& o, const std::string& why) {
        Diagnostic d;
        d.node = o.node;
        d.field = o.name;
        d.message = "--set " + o.text + ": " + why;
        out.push_back(std::move(d));
    };
    const auto types = registryWithGroups(graph, registry);  // overrides change values, never a group's interface
    for (const Override& o : overrides) {
        std::string missing;
        // An id first, as written (ids may hold '/'), then a path into groups.
        Node* node = graph.find(o.node);
        if (!node) node = findNodeAtPath(graph, o.node, &missing);
        if (!node) {
            fail(o, missing);
            continue;
        }
        const NodeDefinition* def = types->resolve(*node);
        if (!def) {
            fail(o, "node \"" + o.node + "\" has an unknown type \"" + node->type + "\"");
            continue;
        }
        const std::string label = "node \"" + o.node + "\" (" + node->type + ")";
        if (def->findSetting(o.name)) {
            node->setSetting(o.name, Json(o.value));  // validation checks enum values, files exist
            continue;
        }
        const InputDef* input = nullptr;
        for (const InputDef& in : def->inputs)
            if (in.name == o.name) input = &in;
        if (!input) {
            std::vector<std::string> names;
            for (const InputDef& in : def->inputs) names.push_back(in.name);
            for (const SettingDef& s : def->settings) names.push_back(s.name);
            fail(o, label + " has no input or setting \"" + o.name + "\" (it has: " + joinedNames(names) + ")");
            continue;
        }
        if (const InputValue* current = node->input(o.name); current && asLink(*current)) {
            const Link& l = *asLink(*current);
            fail(o, label + ": input \"" + o.name + "\" is linked to \"" + l.node + "." + l.output +
                        "\"; --set replaces values, not links");
            continue;
        }
        const std::optional<std::vector<double>> parsed = numbers(o.value);
        const int want = input->type.kind == PortType::Kind::Generic
                             ? 0
                             : componentCount(resolveSettingType(*node, *def, input->type));
        const std::string expected =
            want == 0 ? "a float or 2 to 4 numbers"
                      : std::string(typeName(*typeWithComponents(want))) +
                            (want == 1 ? " (one number)" : " (" + std::to_string(want) + " numbers, comma-separated)");
        if (!parsed || parsed->size() > 4 || (want != 0 && static_cast<int>(parsed->size()) != want)) {
            fail(o, label + ": input \"" + o.name + "\" expects " + expected + ", got \"" + o.value + "\"");
            continue;
        }
        Value v;
        v.size = static_cast<int>(parsed->size());
        for (size_t k = 0; k < parsed->size(); ++k) v.v[k] = (*parsed)[k];
        node->setInput(o.name, v);
    }
    return out;
}

}  // namespace graph
