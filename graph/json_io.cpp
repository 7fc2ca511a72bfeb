// Graph JSON load and canonical save.
#include "graph/json_io.h"

#include "graph/json_locate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <fstream>
#include <optional>
#include <sstream>

namespace graph {

std::pair<int, int> lineAndColumn(std::string_view text, size_t offset) {
    int line = 1, column = 1;
    for (size_t i = 0; i < offset && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return {line, column};
}

namespace {

// [SECTION] Reading

// A value as a message quotes it: a scalar in full, a container by its kind only (dumping one
// would recurse as deep as the file nests).
std::string shown(const Json& j) {
    if (j.is_primitive()) return j.dump();
    return j.is_array() ? "an array" : "an object";
}

class GraphReader {
public:
    GraphReader(LoadResult& result, std::string file) : m_result(result), m_file(std::move(file)) {}

    void error(const std::string& path, const std::string& message, const std::string& node = "",
               const std::string& field = "") {
        Diagnostic d;
        d.message = message;
        d.node = node;
        d.field = field;
        d.path = path;
        d.file = m_file;
        m_result.diagnostics.push_back(std::move(d));
    }

    void checkKeys(const Json& obj, std::initializer_list<const char*> allowed, const std::string& path,
                   const std::string& what, const std::string& node = "") {
        for (const auto& [key, value] : obj.items()) {
            bool known = false;
            std::string list;
            for (const char* a : allowed) {
                known = known || key == a;
                list += (list.empty() ? "" : ", ") + std::string(a);
            }
            if (!known)
                error(path + "/" + key, what + ": unknown field \"" + key + "\" (expected one of: " + list + ")",
                      node, key);
        }
    }

    bool number(const Json& obj, const char* key, double& out, const std::string& path, const std::string& what) {
        auto it = obj.find(key);
        if (it == obj.end()) return false;
        if (!it->is_number() || !std::isfinite(it->get<double>())) {
            error(path + "/" + key, what + ": \"" + key + "\" must be a finite number", "", key);
            return false;
        }
        out = it->get<double>();
        return true;
    }

    bool vec3(const Json& obj, const char* key, Vec3d& out, const std::string& path, const std::string& what) {
        auto it = obj.find(key);
        if (it == obj.end()) return false;
        if (!it->is_array() || it->size() != 3 || !std::all_of(it->begin(), it->end(), [](const Json& x) {
                return x.is_number() && std::isfinite(x.get<double>());
            })) {
            error(path + "/" + key, what + ": \"" + key + "\" must be an array of 3 numbers", "", key);
            return false;
        }
        for (int i = 0; i < 3; ++i) out[i] = (*it)[i].get<double>();
        return true;
    }

    void preview(const Json& j, Preview& p) {
        const std::string path = "/preview";
        if (!j.is_object()) return error(path, "\"preview\" must be an object");
        checkKeys(j, {"mesh", "detail", "camera", "lights", "background", "model", "environment"}, path, "preview");
        if (auto it = j.find("detail"); it != j.end()) {
            if (*it == "fine" || *it == "coarse") p.detail = it->get<std::string>();
            else error(path + "/detail", "preview: unknown detail " + shown(*it) + " (expected one of: fine, coarse)", "", "detail");
        }
        if (auto it = j.find("mesh"); it != j.end()) {
            const std::string mesh = it->is_string() ? it->get<std::string>() : "";
            if (!it->is_string() || (isMeshFile(mesh) && !hasMeshFileExtension(mesh))) {
                error(path + "/mesh", "preview: unknown mesh " + shown(*it) +
                          " (expected one of: sphere, plane, cube, torus, or a mesh file: .obj, .gltf, .glb, .ply, .fbx)",
                      "", "mesh");
            } else {
                if (isMeshFile(mesh)) needsVersion2(path + "/mesh", "preview: a mesh file", "", "mesh");
                p.mesh = mesh;
            }
        }
        if (auto it = j.find("camera"); it != j.end()) {
            if (!it->is_object()) {
                error(path + "/camera", "preview: \"camera\" must be an object", "", "camera");
            } else {
                const std::string cp = path + "/camera";
                checkKeys(*it, {"yaw", "pitch", "distance", "fov"}, cp, "camera");
                number(*it, "yaw", p.camera.yaw, cp, "camera");
                number(*it, "pitch", p.camera.pitch, cp, "camera");
                number(*it, "distance", p.camera.distance, cp, "camera");
                number(*it, "fov", p.camera.fov, cp, "camera");
                if (p.camera.distance <= 0) error(cp + "/distance", "camera: \"distance\" must be positive", "", "distance");
                if (p.camera.fov <= 0 || p.camera.fov >= 180)
                    error(cp + "/fov", "camera: \"fov\" must be between 0 and 180 degrees", "", "fov");
            }
        }
        if (auto it = j.find("lights"); it != j.end()) {
            p.lights.clear();
            if (!it->is_array() || it->size() > 4) {
                error(path + "/lights", "preview: \"lights\" must be an array of at most 4 lights", "", "lights");
            } else {
                for (size_t i = 0; i < it->size(); ++i) p.lights.push_back(light((*it)[i], path + "/lights/" + std::to_string(i)));
            }
        }
        if (j.contains("background")) vec3(j, "background", p.background, path, "preview");
        if (auto it = j.find("environment"); it != j.end()) environment(*it, p.environment);
        if (auto it = j.find("model"); it != j.end()) {
            if (!it->is_object()) {
                error(path + "/model", "preview: \"model\" must be an object", "", "model");
            } else {
                checkKeys(*it, {"scale", "rotation"}, path + "/model", "model");
                vec3(*it, "scale", p.model.scale, path + "/model", "model");
                vec3(*it, "rotation", p.model.rotation, path + "/model", "model");
            }
        }
    }

    void environment(const Json& j, Environment& e) {
        const std::string path = "/preview/environment";
        needsVersion2(path, "preview: \"environment\"", "", "environment");
        if (!j.is_object()) return error(path, "preview: \"environment\" must be an object", "", "environment");
        checkKeys(j, {"file", "rotation", "intensity", "background"}, path, "environment");
        e.enabled = true;
        if (auto it = j.find("file"); it != j.end()) {
            if (it->is_string() && !it->get<std::string>().empty()) e.file = it->get<std::string>();
            else error(path + "/file", "environment: \"file\" must name an image (HDR or EXR)", "", "file");
        }
        number(j, "rotation", e.rotation, path, "environment");
        number(j, "intensity", e.intensity, path, "environment");
        if (e.intensity < 0) error(path + "/intensity", "environment: \"intensity\" must not be negative", "", "intensity");
        if (auto it = j.find("background"); it != j.end()) {
            if (it->is_boolean()) e.background = it->get<bool>();
            else error(path + "/background", "environment: \"background\" must be true or false", "", "background");
        }
    }

    Light light(const Json& j, const std::string& path) {
        Light l;
        if (!j.is_object()) {
            error(path, "light must be an object");
            return l;
        }
        checkKeys(j, {"type", "position", "direction", "color", "intensity", "attenuation", "spot_angle", "spot_blend"},
                  path, "light");
        if (auto it = j.find("type"); it != j.end()) {
            const std::string t = it->is_string() ? it->get<std::string>() : "";
            if (t == "point") l.type = LightType::Point;
            else if (t == "directional") l.type = LightType::Directional;
            else if (t == "spot") l.type = LightType::Spot;
            else error(path + "/type", "light: unknown type " + shown(*it) + " (expected one of: point, directional, spot)", "", "type");
        }
        vec3(j, "position", l.position, path, "light");
        vec3(j, "direction", l.direction, path, "light");
        vec3(j, "color", l.color, path, "light");
        vec3(j, "attenuation", l.attenuation, path, "light");
        number(j, "intensity", l.intensity, path, "light");
        number(j, "spot_angle", l.spotAngle, path, "light");
        number(j, "spot_blend", l.spotBlend, path, "light");
        return l;
    }

    void inputValue(const Json& j, Node& node, const std::string& name, const std::string& path) {
        const std::string what = "node \"" + node.id + "\" (" + node.type + "): input \"" + name + "\"";
        if (j.is_number()) {
            if (!std::isfinite(j.get<double>())) return error(path, what + " must be finite", node.id, name);
            return node.setInput(name, Value::scalar(j.get<double>()));
        }
        if (j.is_array()) {
            Value v;
            bool good = j.size() >= 2 && j.size() <= 4;
            for (size_t i = 0; good && i < j.size(); ++i) {
                good = j[i].is_number() && std::isfinite(j[i].get<double>());
                if (good) v.v[i] = j[i].get<double>();
            }
            if (!good)
                return error(path, what + " must be a number, an array of 2 to 4 numbers, or {\"link\": \"node.output\"}",
                             node.id, name);
            v.size = static_cast<int>(j.size());
            return node.setInput(name, v);
        }
        if (j.is_object() && j.size() == 1 && j.contains("link") && j["link"].is_string()) {
            auto link = parseLinkText(j["link"].get<std::string>());
            if (!link) return error(path + "/link", what + ": link " + j["link"].dump() + " must be \"node.output\"", node.id, name);
            return node.setInput(name, *link);
        }
        error(path, what + " must be a number, an array of 2 to 4 numbers, or {\"link\": \"node.output\"}", node.id, name);
    }

    // A version 2 feature in a file that says version 1: an error that says which version it needs
    // (an old shadegraph would refuse the file, so the version must be right).
    void needsVersion2(const std::string& path, const std::string& what, const std::string& node, const std::string& field) {
        if (m_version < 2)
            error(path, what + " needs format version 2, but the file says version " + std::to_string(m_version) +
                            " (set \"version\": 2)", node, field);
    }

    bool pair(const Json& obj, const char* key, std::array<double, 2>& out, const std::string& path, const std::string& what) {
        auto it = obj.find(key);
        if (it == obj.end()) return false;
        if (!it->is_array() || it->size() != 2 || !(*it)[0].is_number() || !(*it)[1].is_number() ||
            !std::isfinite((*it)[0].get<double>()) || !std::isfinite((*it)[1].get<double>())) {
            error(path + "/" + key, what + ": \"" + key + "\" must be an array of 2 numbers", "", key);
            return false;
        }
        out = {(*it)[0].get<double>(), (*it)[1].get<double>()};
        return true;
    }

    void frames(const Json& j) {
        needsVersion2("/frames", "\"frames\"", "", "frames");
        if (!j.is_array()) return error("/frames", "\"frames\" must be an array", "", "frames");
        for (size_t i = 0; i < j.size(); ++i) {
            const std::string path = "/frames/" + std::to_string(i);
            const Json& f = j[i];
            if (!f.is_object()) {
                error(path, "frame " + std::to_string(i) + " must be an object");
                continue;
            }
            Frame frame;
            auto id = f.find("id");
            if (id == f.end() || !id->is_string() || id->get<std::string>().empty()) {
                error(path + "/id", "frame " + std::to_string(i) + ": \"id\" must be a non-empty string", "", "id");
                continue;
            }
            frame.id = id->get<std::string>();
            const std::string what = "frame \"" + frame.id + "\"";
            if (m_result.graph.findFrame(frame.id)) error(path + "/id", what + ": another frame has this id", "", "id");
            checkKeys(f, {"id", "label", "color", "pos", "size"}, path, what);
            if (auto label = f.find("label"); label != f.end()) {
                if (label->is_string()) frame.label = label->get<std::string>();
                else error(path + "/label", what + ": \"label\" must be a string", "", "label");
            }
            vec3(f, "color", frame.color, path, what);
            pair(f, "pos", frame.pos, path, what);
            if (pair(f, "size", frame.size, path, what) && (frame.size[0] <= 0 || frame.size[1] <= 0))
                error(path + "/size", what + ": \"size\" must be positive", "", "size");
            m_result.graph.frames.push_back(std::move(frame));
        }
    }

    // Node `index` of the array at `arrayPath` ("/nodes", or a group's), appended to `into`.
    void node(const Json& j, size_t index, const std::string& arrayPath, std::vector<Node>& into) {
        const std::string path = arrayPath + "/" + std::to_string(index);
        if (!j.is_object()) return error(path, "node " + std::to_string(index) + " must be an object");
        Node n;
        auto id = j.find("id");
        if (id == j.end() || !id->is_string() || id->get<std::string>().empty()) {
            error(path + "/id", "node " + std::to_string(index) + ": \"id\" must be a non-empty string", "", "id");
            n.id = "#" + std::to_string(index);
        } else {
            n.id = id->get<std::string>();
        }
        auto type = j.find("type");
        if (type == j.end() || !type->is_string()) error(path + "/type", "node \"" + n.id + "\": \"type\" must be a string", n.id, "type");
        else n.type = type->get<std::string>();
        const std::string what = "node \"" + n.id + "\"";
        checkKeys(j, {"id", "type", "frame", "mute", "pos", "inputs", "settings"}, path, what, n.id);
        if (n.type == kRerouteType) needsVersion2(path + "/type", what + " is a reroute", n.id, "type");
        if (auto frame = j.find("frame"); frame != j.end()) {
            if (!frame->is_string() || frame->get<std::string>().empty())
                error(path + "/frame", what + ": \"frame\" must be a frame's id", n.id, "frame");
            else
                n.frame = frame->get<std::string>();
            needsVersion2(path + "/frame", what + ": \"frame\"", n.id, "frame");
        }
        if (auto mute = j.find("mute"); mute != j.end()) {
            if (!mute->is_boolean()) error(path + "/mute", what + ": \"mute\" must be true or false", n.id, "mute");
            else n.mute = mute->get<bool>();
            needsVersion2(path + "/mute", what + ": \"mute\"", n.id, "mute");
        }
        if (auto pos = j.find("pos"); pos != j.end()) {
            if (!pos->is_array() || pos->size() != 2 || !(*pos)[0].is_number() || !(*pos)[1].is_number())
                error(path + "/pos", what + ": \"pos\" must be [x, y]", n.id, "pos");
            else
                n.pos = {(*pos)[0].get<double>(), (*pos)[1].get<double>()};
        }
        if (auto inputs = j.find("inputs"); inputs != j.end()) {
            if (!inputs->is_object()) error(path + "/inputs", what + ": \"inputs\" must be an object", n.id, "inputs");
            else
                for (const auto& [name, value] : inputs->items()) inputValue(value, n, name, path + "/inputs/" + name);
        }
        if (auto settings = j.find("settings"); settings != j.end()) {
            if (!settings->is_object()) {
                error(path + "/settings", what + ": \"settings\" must be an object", n.id, "settings");
            } else {
                for (const auto& [name, value] : settings->items()) {
                    if (value.is_string() || value.is_number() || value.is_boolean()) n.setSetting(name, value);
                    else error(path + "/settings/" + name, what + ": setting \"" + name + "\" must be a string, number or boolean", n.id, name);
                }
            }
        }
        into.push_back(std::move(n));
    }

    // A group's interface socket; `input` also reads the default and UI range.
    std::optional<GroupPort> groupPort(const Json& j, const std::string& path, const std::string& what, bool input) {
        if (!j.is_object()) {
            error(path, what + " must be an object");
            return std::nullopt;
        }
        GroupPort port;
        auto name = j.find("name");
        if (name == j.end() || !name->is_string() || name->get<std::string>().empty() ||
            name->get<std::string>().find('.') != std::string::npos) {
            error(path + "/name", what + ": \"name\" must be a non-empty string without \".\" (links are node.socket)", "", "name");
            return std::nullopt;
        }
        port.name = name->get<std::string>();
        const std::string label = what + " \"" + port.name + "\"";
        if (input) checkKeys(j, {"name", "type", "default", "ui", "doc"}, path, label);
        else checkKeys(j, {"name", "type", "doc"}, path, label);
        auto type = j.find("type");
        const std::optional<ValueType> t =
            type != j.end() && type->is_string() ? parseTypeName(type->get<std::string>()) : std::nullopt;
        if (!t) {
            error(path + "/type", label + ": \"type\" must be one of float, vec2, vec3, vec4", "", "type");
            return std::nullopt;
        }
        port.type = *t;
        port.defaultValue.size = componentCount(port.type);
        if (auto doc = j.find("doc"); doc != j.end()) {
            if (doc->is_string()) port.doc = doc->get<std::string>();
            else error(path + "/doc", label + ": \"doc\" must be a string", "", "doc");
        }
        if (!input) return port;
        if (auto def = j.find("default"); def != j.end()) {
            // Shaders compute in 32-bit floats: a larger default would be infinite (and not GLSL).
            auto representable = [](const Json& x) {
                return x.is_number() && std::fabs(x.get<double>()) <= std::numeric_limits<float>::max();
            };
            const bool scalar = representable(*def);
            bool good = scalar ? port.type == ValueType::Float
                               : def->is_array() && def->size() == static_cast<size_t>(componentCount(port.type));
            for (size_t c = 0; good && !scalar && c < def->size(); ++c) good = representable((*def)[c]);
            if (!good) {
                error(path + "/default", label + ": \"default\" must be " +
                                             (port.type == ValueType::Float ? std::string("a number")
                                                                            : "an array of " + std::to_string(componentCount(port.type)) + " numbers") +
                                             " within a 32-bit float's range",
                      "", "default");
            } else if (scalar) {
                port.defaultValue = Value::scalar(def->get<double>());
            } else {
                for (size_t c = 0; c < def->size(); ++c) port.defaultValue.v[c] = (*def)[c].get<double>();
            }
        }
        if (auto ui = j.find("ui"); ui != j.end()) {
            if (!ui->is_object()) return error(path + "/ui", label + ": \"ui\" must be an object", "", "ui"), port;
            checkKeys(*ui, {"min", "max", "color"}, path + "/ui", label + ": \"ui\"");
            for (const char* bound : {"min", "max"}) {
                auto b = ui->find(bound);
                if (b == ui->end()) continue;
                if (!b->is_number() || !std::isfinite(b->get<double>())) {
                    error(path + "/ui/" + bound, label + ": \"" + bound + "\" must be a number", "", bound);
                    continue;
                }
                (std::string(bound) == "min" ? port.min : port.max) = b->get<double>();
            }
            if (auto color = ui->find("color"); color != ui->end()) {
                if (color->is_boolean()) port.isColor = color->get<bool>();
                else error(path + "/ui/color", label + ": \"color\" must be true or false", "", "color");
            }
        }
        return port;
    }

    void groups(const Json& j) {
        needsVersion2("/groups", "\"groups\"", "", "groups");
        if (!j.is_object()) return error("/groups", "\"groups\" must be an object that maps a group's name to its definition", "", "groups");
        for (const auto& [name, body] : j.items()) {
            const std::string path = "/groups/" + name;
            const std::string what = "group \"" + name + "\"";
            if (name.empty() || name.find_first_of("./") != std::string::npos) {
                error(path, "group name \"" + name + "\" must be non-empty, without \".\" or \"/\"", "", "groups");
                continue;
            }
            if (!body.is_object()) {
                error(path, what + " must be an object");
                continue;
            }
            checkKeys(body, {"category", "doc", "inputs", "outputs", "nodes"}, path, what);
            Group group;
            group.name = name;
            for (auto [key, into] : {std::pair<const char*, std::string*>{"category", &group.category}, {"doc", &group.doc}}) {
                auto it = body.find(key);
                if (it == body.end()) continue;
                if (it->is_string()) *into = it->get<std::string>();
                else error(path + "/" + key, what + ": \"" + key + "\" must be a string", "", key);
            }
            for (const bool input : {true, false}) {
                const char* key = input ? "inputs" : "outputs";
                auto ports = body.find(key);
                if (ports == body.end()) continue;
                if (!ports->is_array()) {
                    error(path + "/" + key, what + ": \"" + key + "\" must be an array", "", key);
                    continue;
                }
                std::vector<GroupPort>& into = input ? group.inputs : group.outputs;
                for (size_t k = 0; k < ports->size(); ++k) {
                    const std::string portPath = path + "/" + key + "/" + std::to_string(k);
                    auto port = groupPort((*ports)[k], portPath, what + ": " + (input ? "input" : "output"), input);
                    if (!port) continue;
                    const bool taken = std::any_of(into.begin(), into.end(), [&](const GroupPort& p) { return p.name == port->name; });
                    if (taken) error(portPath + "/name", what + ": two " + key + " are named \"" + port->name + "\"", "", "name");
                    else into.push_back(std::move(*port));
                }
            }
            auto nodes = body.find("nodes");
            if (nodes == body.end() || !nodes->is_array()) {
                error(path + "/nodes", what + ": \"nodes\" must be an array", "", "nodes");
                continue;
            }
            for (size_t i = 0; i < nodes->size(); ++i) node((*nodes)[i], i, path + "/nodes", group.nodes);
            m_result.graph.groups.push_back(std::move(group));
        }
    }

    void document(const Json& j) {
        if (!j.is_object()) return error("", "a graph file must hold a JSON object");
        auto format = j.find("format");
        if (format == j.end() || *format != "shadegraph")
            return error("/format", "not a shadegraph file: \"format\" must be \"shadegraph\"", "", "format");
        auto version = j.find("version");
        if (version == j.end() || !version->is_number_integer() || version->get<long long>() < 1)
            return error("/version", "\"version\" must be a positive integer (this shadegraph reads versions 1 to " + std::to_string(kFormatVersion) + ")", "", "version");
        if (version->get<long long>() > kFormatVersion)
            return error("/version", "this file is version " + version->dump() + ", newer than this shadegraph reads (" +
                                         std::to_string(kFormatVersion) + "); update shadegraph to open it", "", "version");
        m_version = static_cast<int>(version->get<long long>());
        checkKeys(j, {"format", "version", "name", "shading", "preview", "groups", "frames", "nodes"}, "", "graph");
        Graph& g = m_result.graph;
        if (auto name = j.find("name"); name != j.end()) {
            if (name->is_string()) g.name = name->get<std::string>();
            else error("/name", "\"name\" must be a string", "", "name");
        }
        if (auto shading = j.find("shading"); shading != j.end()) {
            if (*shading == "fragment") g.shading = Shading::Fragment;
            else if (*shading == "vertex") g.shading = Shading::Vertex;
            else error("/shading", "unknown shading " + shown(*shading) + " (expected one of: fragment, vertex)", "", "shading");
        }
        if (auto preview = j.find("preview"); preview != j.end()) this->preview(*preview, g.preview);
        if (auto groups = j.find("groups"); groups != j.end()) this->groups(*groups);
        if (auto frames = j.find("frames"); frames != j.end()) this->frames(*frames);
        auto nodes = j.find("nodes");
        if (nodes == j.end() || !nodes->is_array()) return error("/nodes", "\"nodes\" must be an array", "", "nodes");
        for (size_t i = 0; i < nodes->size(); ++i) node((*nodes)[i], i, "/nodes", g.nodes);
        for (size_t i = 0; i < g.nodes.size(); ++i)
            if (!g.nodes[i].frame.empty() && !g.findFrame(g.nodes[i].frame))
                error("/nodes/" + std::to_string(i) + "/frame",
                      "node \"" + g.nodes[i].id + "\": no frame has the id \"" + g.nodes[i].frame + "\"", g.nodes[i].id, "frame");
    }

private:
    LoadResult& m_result;
    std::string m_file;
    int m_version = 1;
};

// [SECTION] Writing

std::string numberText(double x) {
    if (std::isfinite(x) && x == std::floor(x) && std::fabs(x) < 1e15) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.0f", x);
        return std::string(buf) == "-0" ? "0" : buf;
    }
    return Json(x).dump();
}

std::string scalarText(const Json& j) { return j.is_number_float() ? numberText(j.get<double>()) : j.dump(); }

constexpr size_t kInlineWidth = 100;

// Inline text of a value if it is short and holds no object or array deeper than one level.
bool inlineText(const Json& j, std::string& out, int depth = 0) {
    if (j.is_primitive()) {
        out += scalarText(j);
        return true;
    }
    if (depth >= 2) return false;
    const bool isObject = j.is_object();
    out += isObject ? "{" : "[";
    bool first = true;
    for (auto it = j.begin(); it != j.end(); ++it) {
        if (!first) out += ", ";
        first = false;
        if (isObject) out += Json(it.key()).dump() + ": ";
        if (!inlineText(*it, out, depth + 1)) return false;
    }
    out += isObject ? "}" : "]";
    return out.size() <= kInlineWidth;
}

// Our own documents are at most a few levels deep (settings hold only scalars), so recursion is bounded.
void write(const Json& j, std::string& out, int indent) {
    if (j.is_primitive()) {  // however long (a custom node's code): a scalar is never broken up
        out += scalarText(j);
        return;
    }
    std::string flat;
    if (inlineText(j, flat) && flat.size() + indent <= kInlineWidth) {
        out += flat;
        return;
    }
    const bool isObject = j.is_object();
    const std::string pad(indent + 2, ' ');
    out += isObject ? "{\n" : "[\n";
    bool first = true;
    for (auto it = j.begin(); it != j.end(); ++it) {
        if (!first) out += ",\n";
        first = false;
        out += pad;
        if (isObject) out += Json(it.key()).dump() + ": ";
        write(*it, out, indent + 2);
    }
    out += "\n" + std::string(indent, ' ') + (isObject ? "}" : "]");
}

Json toJson(const Vec3d& v) { return Json::array({v[0], v[1], v[2]}); }

Json toJson(const Value& v) {
    if (v.size == 1) return v.v[0];
    Json a = Json::array();
    for (int i = 0; i < v.size; ++i) a.push_back(v.v[i]);
    return a;
}

Json toJson(const Light& l) {
    Json j;
    j["type"] = l.type == LightType::Point ? "point" : l.type == LightType::Directional ? "directional" : "spot";
    if (l.type != LightType::Directional) j["position"] = toJson(l.position);
    if (l.type != LightType::Point) j["direction"] = toJson(l.direction);
    j["color"] = toJson(l.color);
    j["intensity"] = l.intensity;
    if (l.type != LightType::Directional && l.attenuation != Vec3d{1.0, 0.0, 0.0})
        j["attenuation"] = toJson(l.attenuation);
    if (l.type == LightType::Spot) {
        j["spot_angle"] = l.spotAngle;
        j["spot_blend"] = l.spotBlend;
    }
    return j;
}

// JSON nested deeper than this is refused before it is parsed: ordered_json copies an object's
// values (recursively) when the object grows, so a deep value would become stack depth. Graph
// files nest six levels at most.
constexpr int kMaxNesting = 100;
// And objects with more members than this: ordered_json looks keys up one by one, so reading an
// object takes time quadratic in its size. Graph objects have a dozen members; arrays (the
// nodes) are not limited.
constexpr int kMaxMembers = 10000;

// Where the text first nests too deep or holds too large an object, and which; nothing if neither.
// Brackets and commas in strings do not count.
std::optional<std::pair<size_t, std::string>> shapeProblem(std::string_view text) {
    std::string open;           // the open brackets, innermost last
    std::vector<int> members;   // commas seen in each open bracket
    bool inString = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            if (c == '\\') ++i;
            else if (c == '"') inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            if (static_cast<int>(open.size()) == kMaxNesting) return std::pair{i, "nested deeper than " + std::to_string(kMaxNesting) + " levels"};
            open += c;
            members.push_back(0);
        } else if ((c == ']' || c == '}') && !open.empty()) {
            open.pop_back();
            members.pop_back();
        } else if (c == ',' && !open.empty() && open.back() == '{' && ++members.back() >= kMaxMembers) {
            return std::pair{i, "an object with more than " + std::to_string(kMaxMembers) + " members"};
        }
    }
    return std::nullopt;
}

}  // namespace

LoadResult parseGraph(std::string_view text, const std::string& file, const std::filesystem::path& baseDir) {
    LoadResult result;
    result.graph.baseDir = baseDir;
    if (const auto problem = shapeProblem(text)) {
        Diagnostic d;
        d.file = file;
        std::tie(d.line, d.column) = lineAndColumn(text, problem->first);
        d.message = "malformed JSON: " + problem->second;
        result.diagnostics.push_back(d);
        return result;
    }
    Json j;
    try {
        j = Json::parse(text.begin(), text.end());
    } catch (const Json::parse_error& e) {
        Diagnostic d;
        d.file = file;
        const size_t offset = e.byte > 0 ? e.byte - 1 : 0;
        std::tie(d.line, d.column) = lineAndColumn(text, offset);
        std::string what = e.what();
        const auto colon = what.find("syntax error");
        d.message = "malformed JSON: " + (colon == std::string::npos ? what : what.substr(colon));
        result.diagnostics.push_back(d);
        return result;
    } catch (const Json::exception& e) {  // e.g. a number too large for a double
        result.diagnostics.push_back({Severity::Error, std::string("malformed JSON: ") + e.what(), "", "", "", file});
        return result;
    }
    try {
        GraphReader(result, file).document(j);
        addLineNumbers(result.diagnostics, text);
    } catch (const Json::exception& e) {  // a shape the reader did not foresee: still an error, not a crash
        result.diagnostics.push_back({Severity::Error, std::string("unreadable graph: ") + e.what(), "", "", "", file});
    }
    return result;
}

LoadResult loadGraphFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        LoadResult r;
        r.diagnostics.push_back({Severity::Error, "cannot open file", "", "", "", path.string()});
        return r;
    }
    std::stringstream ss;
    ss << in.rdbuf();
    const std::filesystem::path base = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
    return parseGraph(ss.str(), path.string(), base);
}

namespace {

Json nodesToJson(const std::vector<Node>& nodes) {
    Json out = Json::array();
    for (const auto& n : nodes) {
        Json node;
        node["id"] = n.id;
        node["type"] = n.type;
        if (!n.frame.empty()) node["frame"] = n.frame;
        if (n.mute) node["mute"] = true;
        node["pos"] = Json::array({n.pos[0], n.pos[1]});
        if (!n.inputs.empty()) {
            Json inputs = Json::object();
            for (const auto& [name, value] : n.inputs) {
                if (const Link* l = asLink(value)) inputs[name] = {{"link", l->node + "." + l->output}};
                else inputs[name] = toJson(*asConstant(value));
            }
            node["inputs"] = inputs;
        }
        if (!n.settings.empty()) {
            Json settings = Json::object();
            for (const auto& [name, value] : n.settings) settings[name] = value;
            node["settings"] = settings;
        }
        out.push_back(node);
    }
    return out;
}

// The file's own groups (a library's are the library's to save), keyed by name.
Json groupsToJson(const std::vector<Group>& all) {
    Json groups = Json::object();
    for (const Group& group : all) {
        if (!group.library.empty()) continue;  // the library's to save
        Json body = Json::object();
        if (!group.category.empty()) body["category"] = group.category;
        if (!group.doc.empty()) body["doc"] = group.doc;
        for (const bool input : {true, false}) {
            Json ports = Json::array();
            for (const GroupPort& port : input ? group.inputs : group.outputs) {
                Json p;
                p["name"] = port.name;
                p["type"] = std::string(typeName(port.type));
                if (input) p["default"] = toJson(port.defaultValue);
                Json ui = Json::object();
                if (port.min) ui["min"] = *port.min;
                if (port.max) ui["max"] = *port.max;
                if (port.isColor) ui["color"] = true;
                if (input && !ui.empty()) p["ui"] = ui;
                if (!port.doc.empty()) p["doc"] = port.doc;
                ports.push_back(p);
            }
            body[input ? "inputs" : "outputs"] = ports;
        }
        body["nodes"] = nodesToJson(group.nodes);
        groups[group.name] = body;
    }
    return groups;
}

}  // namespace

std::string serializeGraph(const Graph& g) {
    Json j;
    j["format"] = "shadegraph";
    j["version"] = formatVersionNeeded(g);
    j["name"] = g.name;
    j["shading"] = g.shading == Shading::Vertex ? "vertex" : "fragment";
    Json p;
    p["mesh"] = g.preview.mesh;
    if (g.preview.detail != "fine") p["detail"] = g.preview.detail;
    p["camera"] = {{"yaw", g.preview.camera.yaw},
                   {"pitch", g.preview.camera.pitch},
                   {"distance", g.preview.camera.distance},
                   {"fov", g.preview.camera.fov}};
    p["lights"] = Json::array();
    for (const auto& l : g.preview.lights) p["lights"].push_back(toJson(l));
    p["background"] = toJson(g.preview.background);
    if (g.preview.model.scale != Vec3d{1, 1, 1} || g.preview.model.rotation != Vec3d{0, 0, 0})
        p["model"] = {{"scale", toJson(g.preview.model.scale)}, {"rotation", toJson(g.preview.model.rotation)}};
    if (g.preview.environment.enabled) {
        Json e = Json::object();
        if (!g.preview.environment.file.empty()) e["file"] = g.preview.environment.file;
        if (g.preview.environment.rotation != 0) e["rotation"] = g.preview.environment.rotation;
        if (g.preview.environment.intensity != 1) e["intensity"] = g.preview.environment.intensity;
        if (g.preview.environment.background) e["background"] = true;
        p["environment"] = e;
    }
    j["preview"] = p;
    if (std::any_of(g.groups.begin(), g.groups.end(), [](const Group& group) { return group.library.empty(); }))
        j["groups"] = groupsToJson(g.groups);
    if (!g.frames.empty()) {
        j["frames"] = Json::array();
        for (const Frame& f : g.frames)
            j["frames"].push_back({{"id", f.id}, {"label", f.label}, {"color", toJson(f.color)},
                                   {"pos", Json::array({f.pos[0], f.pos[1]})}, {"size", Json::array({f.size[0], f.size[1]})}});
    }
    j["nodes"] = nodesToJson(g.nodes);
    std::string out;
    write(j, out, 0);
    out += "\n";
    return out;
}

std::string serializeGroupFile(const std::vector<Group>& groups) {
    Json j;
    j["format"] = "shadegraph";
    j["version"] = 2;  // groups are a version 2 feature
    j["groups"] = groupsToJson(groups);
    std::string out;
    write(j, out, 0);
    out += "\n";
    return out;
}

bool saveGraphFile(const Graph& graph, const std::filesystem::path& path, std::string* error,
                   const AtomicWriteOptions& options) {
    return writeFileAtomically(path, serializeGraph(graph), error, options);
}

}  // namespace graph
