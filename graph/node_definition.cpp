// Parsing of node definition files (shaders/nodes/*.json) and their catalogue form.
#include "graph/node_definition.h"

#include <algorithm>

namespace graph {

std::string PortType::describe() const {
    switch (kind) {
        case Kind::Fixed: return std::string(typeName(fixed));
        case Kind::Generic: return "T";
        case Kind::FromSetting: return "$" + setting;
    }
    return "";
}

const std::vector<ContextValue>& contextValues() {
    static const std::vector<ContextValue> values = {
        {"texcoord", "sg_texcoord", ValueType::Vec2},   {"position", "sg_position", ValueType::Vec3},
        {"normal", "sg_normal", ValueType::Vec3},       {"tangent", "sg_tangent", ValueType::Vec3},
        {"bitangent", "sg_bitangent", ValueType::Vec3}, {"view_dir", "sg_view_dir", ValueType::Vec3},
        {"time", "u_time", ValueType::Float},
        // The ray from the camera to the point (eye space: the camera is at the origin).
        {"view_ray", "(-sg_view_dir)", ValueType::Vec3},
        // The view ray mirrored about the normal: what a mirror shows.
        {"reflection", "reflect(-sg_view_dir, sg_normal)", ValueType::Vec3},
    };
    return values;
}

const ContextValue* findContextValue(const std::string& name) {
    for (const auto& c : contextValues())
        if (c.name == name) return &c;
    return nullptr;
}

template <typename Defs>
static auto findNamed(const Defs& defs, const std::string& name) -> decltype(&defs[0]) {
    for (const auto& d : defs)
        if (d.name == name) return &d;
    return nullptr;
}

template <typename Defs>
static int indexNamed(const Defs& defs, const std::string& name) {
    for (size_t i = 0; i < defs.size(); ++i)
        if (defs[i].name == name) return static_cast<int>(i);
    return -1;
}

const InputDef* NodeDefinition::findInput(const std::string& name) const { return findNamed(inputs, name); }
const OutputDef* NodeDefinition::findOutput(const std::string& name) const { return findNamed(outputs, name); }
const SettingDef* NodeDefinition::findSetting(const std::string& name) const {
    return findNamed(settings, name);
}
int NodeDefinition::inputIndex(const std::string& name) const { return indexNamed(inputs, name); }
int NodeDefinition::outputIndex(const std::string& name) const { return indexNamed(outputs, name); }

namespace {

// Reads one definition, reporting each problem against its file and JSON path.
class DefinitionReader {
public:
    DefinitionReader(std::string file, std::vector<Diagnostic>& diagnostics)
        : m_file(std::move(file)), m_diagnostics(diagnostics) {}

    bool ok() const { return m_ok; }

    void fail(const std::string& path, const std::string& message) {
        Diagnostic d;
        d.message = "node definition: " + message;
        d.path = path;
        d.file = m_file;
        m_diagnostics.push_back(d);
        m_ok = false;
    }

    std::string str(const Json& obj, const char* key, const std::string& path, bool required) {
        auto it = obj.find(key);
        if (it == obj.end()) {
            if (required) fail(path, std::string("missing \"") + key + "\"");
            return "";
        }
        if (!it->is_string()) {
            fail(path + "/" + key, std::string("\"") + key + "\" must be a string");
            return "";
        }
        return it->get<std::string>();
    }

    std::vector<std::string> strings(const Json& obj, const char* key, const std::string& path) {
        std::vector<std::string> out;
        auto it = obj.find(key);
        if (it == obj.end()) return out;
        if (!it->is_array()) {
            fail(path + "/" + key, std::string("\"") + key + "\" must be an array of strings");
            return out;
        }
        for (const auto& s : *it) {
            if (s.is_string()) out.push_back(s.get<std::string>());
            else fail(path + "/" + key, std::string("\"") + key + "\" must be an array of strings");
        }
        return out;
    }

    PortType portType(const Json& obj, const std::string& path) {
        const std::string text = str(obj, "type", path, true);
        PortType t;
        if (text == "T") {
            t.kind = PortType::Kind::Generic;
        } else if (!text.empty() && text[0] == '$') {
            t.kind = PortType::Kind::FromSetting;
            t.setting = text.substr(1);
        } else if (auto v = parseTypeName(text)) {
            t.fixed = *v;
        } else if (!text.empty()) {
            fail(path + "/type", "unknown port type \"" + text + "\" (expected float, vec2, vec3, vec4, T or $setting)");
        }
        return t;
    }

    InputDef input(const Json& j, const std::string& path) {
        InputDef in;
        in.name = str(j, "name", path, true);
        in.type = portType(j, path);
        in.doc = str(j, "doc", path, false);
        auto def = j.find("default");
        if (def != j.end() && def->is_string()) {
            const std::string text = def->get<std::string>();
            const ContextValue* ctx = text.size() > 1 && text[0] == '@' ? findContextValue(text.substr(1)) : nullptr;
            if (!ctx) fail(path + "/default", "unknown context default \"" + text + "\"");
            else in.contextDefault = ctx->name;
        } else if (def != j.end() && def->is_number()) {
            in.defaultValue = Value::scalar(def->get<double>());
        } else if (def != j.end() && def->is_array() && !def->empty() && def->size() <= 4) {
            in.defaultValue.size = static_cast<int>(def->size());
            for (size_t i = 0; i < def->size(); ++i) in.defaultValue.v[i] = (*def)[i].get<double>();
        } else if (def != j.end()) {
            fail(path + "/default", "default must be a number, an array of 2-4 numbers or \"@context\"");
        }
        if (in.type.kind == PortType::Kind::Fixed && in.contextDefault.empty() &&
            in.defaultValue.size != componentCount(in.type.fixed))
            fail(path + "/default", "default of \"" + in.name + "\" does not have " +
                                        std::to_string(componentCount(in.type.fixed)) + " components");
        in.samples = strings(j, "samples", path);
        if (in.isFunction() && in.type.kind != PortType::Kind::Fixed)
            fail(path + "/samples", "a function input needs a fixed type");
        if (auto ui = j.find("ui"); ui != j.end() && ui->is_object()) {
            if (ui->contains("min")) in.min = (*ui)["min"].get<double>();
            if (ui->contains("max")) in.max = (*ui)["max"].get<double>();
            in.isColor = ui->value("color", false);
        }
        return in;
    }

    OutputDef output(const Json& j, const std::string& path) {
        OutputDef out;
        out.name = str(j, "name", path, true);
        out.type = portType(j, path);
        out.expr = str(j, "expr", path, false);
        out.alias = str(j, "alias", path, false);
        out.doc = str(j, "doc", path, false);
        out.uses = strings(j, "uses", path);
        out.glslVersion = j.value("glsl_version", 0);
        const std::string exprType = str(j, "expr_type", path, false);
        if (!exprType.empty()) {
            out.exprType = parseTypeName(exprType);
            if (!out.exprType) fail(path + "/expr_type", "unknown expr_type \"" + exprType + "\"");
        }
        return out;
    }

    SettingDef setting(const Json& j, const std::string& path) {
        SettingDef s;
        s.name = str(j, "name", path, true);
        s.doc = str(j, "doc", path, false);
        s.defaultValue = str(j, "default", path, false);
        const std::string kind = str(j, "kind", path, false);
        if (kind == "enum" || kind.empty()) s.kind = SettingDef::Kind::Enum;
        else if (kind == "file") s.kind = SettingDef::Kind::File;
        else if (kind == "string") s.kind = SettingDef::Kind::String;
        else fail(path + "/kind", "unknown setting kind \"" + kind + "\" (expected enum, file, string)");
        s.values = strings(j, "values", path);
        if (s.kind == SettingDef::Kind::Enum &&
            std::find(s.values.begin(), s.values.end(), s.defaultValue) == s.values.end())
            fail(path + "/default", "enum setting \"" + s.name + "\" needs a default among its values");
        return s;
    }

private:
    std::string m_file;
    std::vector<Diagnostic>& m_diagnostics;
    bool m_ok = true;
};

}  // namespace

std::optional<NodeDefinition> parseNodeDefinition(const std::string& jsonText, const std::string& glsl,
                                                  const std::string& file,
                                                  std::vector<Diagnostic>& diagnostics) {
    DefinitionReader r(file, diagnostics);
    Json j;
    try {
        j = Json::parse(jsonText);
    } catch (const Json::exception& e) {
        r.fail("", std::string("not valid JSON: ") + e.what());
        return std::nullopt;
    }
    if (!j.is_object()) {
        r.fail("", "must be a JSON object");
        return std::nullopt;
    }
    NodeDefinition def;
    try {
        def.type = r.str(j, "name", "", true);
        def.category = r.str(j, "category", "", true);
        def.doc = r.str(j, "doc", "", true);
        def.function = r.str(j, "function", "", false);
        def.glsl = glsl;
        def.uses = r.strings(j, "uses", "");
        def.samplers = r.strings(j, "samplers", "");
        def.glslVersion = j.value("glsl_version", 330);
        def.isOutput = j.value("output", false);
        def.portsFromCode = j.value("ports_from", "") == "code";
        auto list = [&](const char* key) -> const Json& {
            static const Json empty = Json::array();
            auto it = j.find(key);
            if (it == j.end()) return empty;
            if (!it->is_array()) r.fail(std::string("/") + key, std::string("\"") + key + "\" must be an array");
            return it->is_array() ? *it : empty;
        };
        const Json& inputs = list("inputs");
        for (size_t i = 0; i < inputs.size(); ++i) def.inputs.push_back(r.input(inputs[i], "/inputs/" + std::to_string(i)));
        const Json& outputs = list("outputs");
        for (size_t i = 0; i < outputs.size(); ++i)
            def.outputs.push_back(r.output(outputs[i], "/outputs/" + std::to_string(i)));
        const Json& settings = list("settings");
        for (size_t i = 0; i < settings.size(); ++i)
            def.settings.push_back(r.setting(settings[i], "/settings/" + std::to_string(i)));
    } catch (const Json::exception& e) {
        r.fail("", std::string("malformed: ") + e.what());
        return std::nullopt;
    }

    // Cross-checks: every output is computed somehow, every $setting type names an enum setting.
    for (const auto& out : def.outputs) {
        if (!out.alias.empty()) {
            const InputDef* in = def.findInput(out.alias);
            if (!in || in->isFunction() || in->type.describe() != out.type.describe() || !out.expr.empty())
                r.fail("/outputs", "output \"" + out.name + "\": alias must name an input of the same type, without an expr");
            continue;
        }
        if (out.expr.empty() && def.function.empty() && !def.portsFromCode)
            r.fail("/outputs", "output \"" + out.name + "\" has no expr and the node has no function");
    }
    auto checkSettingType = [&](const PortType& t, const std::string& port) {
        if (t.kind != PortType::Kind::FromSetting) return;
        const SettingDef* s = def.findSetting(t.setting);
        if (!s || s->kind != SettingDef::Kind::Enum) {
            r.fail("", "port \"" + port + "\" takes its type from missing enum setting \"" + t.setting + "\"");
            return;
        }
        for (const auto& v : s->values)
            if (!parseTypeName(v)) r.fail("", "setting \"" + s->name + "\" value \"" + v + "\" is not a type");
    };
    for (const auto& in : def.inputs) checkSettingType(in.type, in.name);
    for (const auto& out : def.outputs) checkSettingType(out.type, out.name);
    if (!def.function.empty() && !def.portsFromCode && def.glsl.find(def.function) == std::string::npos)
        r.fail("/function", "function \"" + def.function + "\" is not in the node's .glsl file");
    if (def.isOutput && !def.outputs.empty()) r.fail("/outputs", "an output node has no outputs");
    if (!r.ok()) return std::nullopt;
    return def;
}

namespace {

// GLSL text with comments blanked out (same length, so offsets still match the code).
std::string withoutComments(const std::string& code) {
    std::string out = code;
    for (size_t i = 0; i + 1 < out.size(); ++i) {
        if (out[i] == '/' && out[i + 1] == '/') {
            while (i < out.size() && out[i] != '\n') out[i++] = ' ';
        } else if (out[i] == '/' && out[i + 1] == '*') {
            const size_t end = out.find("*/", i + 2);
            const size_t stop = end == std::string::npos ? out.size() : end + 2;
            for (; i < stop; ++i)
                if (out[i] != '\n') out[i] = ' ';
        }
    }
    return out;
}

bool isIdentifier(const std::string& s) {
    if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
    return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

std::vector<std::string> words(const std::string& s) {
    std::vector<std::string> out;
    std::string word;
    for (char c : s + " ") {
        if (std::isspace(static_cast<unsigned char>(c))) {
            if (!word.empty()) out.push_back(word);
            word.clear();
        } else {
            word += c;
        }
    }
    return out;
}

}  // namespace

bool definePortsFromCode(const std::string& code, const std::string& functionName, NodeDefinition& def,
                         std::string* error) {
    auto fail = [&](const std::string& why) {
        if (error) *error = why;
        return false;
    };
    const std::string text = withoutComments(code);
    const size_t open = text.find('(');
    const size_t close = text.find(')', open == std::string::npos ? 0 : open);
    if (open == std::string::npos || close == std::string::npos)
        return fail("expected a function: void name(float a, out vec3 result) { ... }");
    const std::vector<std::string> head = words(text.substr(0, open));
    if (head.size() != 2 || head[0] != "void" || !isIdentifier(head[1]))
        return fail("the code must start with \"void name(\" (a function returning its results as out parameters)");
    if (text.find('{', close) == std::string::npos) return fail("the function has no body { ... }");
    def.inputs.clear();
    def.outputs.clear();
    std::string params = text.substr(open + 1, close - open - 1);
    size_t start = 0;
    while (start <= params.size()) {
        size_t comma = params.find(',', start);
        if (comma == std::string::npos) comma = params.size();
        std::vector<std::string> w = words(params.substr(start, comma - start));
        start = comma + 1;
        if (w.empty()) {
            if (comma == params.size() && def.inputs.empty() && def.outputs.empty()) break;
            return fail("empty parameter in the function's parameter list");
        }
        bool isOut = false;
        if (w[0] == "in" || w[0] == "out" || w[0] == "inout") {
            isOut = w[0] != "in";
            w.erase(w.begin());
        }
        if (w.size() != 2 || !isIdentifier(w[1])) return fail("cannot read parameter \"" + params.substr(0, 40) + "\"");
        const auto type = parseTypeName(w[0]);
        if (!type) return fail("parameter \"" + w[1] + "\" has type " + w[0] + "; ports are float, vec2, vec3 or vec4");
        if (isOut) {
            OutputDef out;
            out.name = w[1];
            out.type.fixed = *type;
            out.doc = "out " + w[0] + " " + w[1];
            def.outputs.push_back(out);
        } else {
            InputDef in;
            in.name = w[1];
            in.type.fixed = *type;
            in.defaultValue.size = componentCount(*type);
            in.doc = w[0] + " " + w[1];
            def.inputs.push_back(in);
        }
    }
    if (def.outputs.empty()) return fail("the function needs at least one out parameter (the node's outputs)");
    def.function = functionName;
    // Rename the function so that several custom nodes never clash.
    def.glsl = code.substr(0, code.find(head[1], text.find("void") + 4)) + functionName +
               code.substr(code.find(head[1], text.find("void") + 4) + head[1].size());
    return true;
}

Json definitionToJson(const NodeDefinition& def) {
    Json j;
    j["name"] = def.type;
    j["category"] = def.category;
    j["doc"] = def.doc;
    j["inputs"] = Json::array();
    for (const auto& in : def.inputs) {
        Json i;
        i["name"] = in.name;
        i["type"] = in.type.describe();
        if (!in.contextDefault.empty()) {
            i["default"] = "@" + in.contextDefault;
        } else if (in.defaultValue.size == 1) {
            i["default"] = in.defaultValue.v[0];
        } else {
            i["default"] = Json::array();
            for (int k = 0; k < in.defaultValue.size; ++k) i["default"].push_back(in.defaultValue.v[k]);
        }
        if (in.min) i["min"] = *in.min;
        if (in.max) i["max"] = *in.max;
        if (in.isColor) i["color"] = true;
        if (in.isFunction()) i["function_of"] = "texcoord";
        i["doc"] = in.doc;
        j["inputs"].push_back(i);
    }
    j["outputs"] = Json::array();
    for (const auto& out : def.outputs) {
        Json o;
        o["name"] = out.name;
        o["type"] = out.type.describe();
        o["doc"] = out.doc;
        j["outputs"].push_back(o);
    }
    j["settings"] = Json::array();
    for (const auto& s : def.settings) {
        Json o;
        o["name"] = s.name;
        o["kind"] = s.kind == SettingDef::Kind::Enum ? "enum" : s.kind == SettingDef::Kind::File ? "file" : "string";
        if (s.kind == SettingDef::Kind::Enum) o["values"] = s.values;
        o["default"] = s.defaultValue;
        o["doc"] = s.doc;
        j["settings"].push_back(o);
    }
    j["glsl_version"] = def.glslVersion;
    if (def.isOutput) j["output"] = true;
    if (def.portsFromCode) j["ports_from"] = "code";
    return j;
}

}  // namespace graph
