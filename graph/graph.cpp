// Graph model accessors.
#include "graph/graph.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace graph {

Value Value::vec(std::initializer_list<double> xs) {
    Value out;
    out.size = static_cast<int>(std::min<size_t>(xs.size(), 4));
    std::copy_n(xs.begin(), out.size, out.v.begin());
    return out;
}

bool Value::operator==(const Value& o) const {
    return size == o.size && std::equal(v.begin(), v.begin() + size, o.v.begin());
}

std::optional<Link> parseLinkText(const std::string& text) {
    const auto dot = text.rfind('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == text.size()) return std::nullopt;
    return Link{text.substr(0, dot), text.substr(dot + 1)};
}

template <typename Pairs>
static auto findByName(Pairs& pairs, const std::string& name) {
    return std::find_if(pairs.begin(), pairs.end(), [&](const auto& p) { return p.first == name; });
}

const InputValue* Node::input(const std::string& name) const {
    auto it = findByName(inputs, name);
    return it == inputs.end() ? nullptr : &it->second;
}

void Node::setInput(const std::string& name, InputValue value) {
    auto it = findByName(inputs, name);
    if (it == inputs.end()) inputs.emplace_back(name, std::move(value));
    else it->second = std::move(value);
}

bool Node::clearInput(const std::string& name) {
    auto it = findByName(inputs, name);
    if (it == inputs.end()) return false;
    inputs.erase(it);
    return true;
}

const Json* Node::setting(const std::string& name) const {
    auto it = findByName(settings, name);
    return it == settings.end() ? nullptr : &it->second;
}

void Node::setSetting(const std::string& name, Json value) {
    auto it = findByName(settings, name);
    if (it == settings.end()) settings.emplace_back(name, std::move(value));
    else it->second = std::move(value);
}

bool Node::clearSetting(const std::string& name) {
    auto it = findByName(settings, name);
    if (it == settings.end()) return false;
    settings.erase(it);
    return true;
}

Node* Graph::find(const std::string& id) {
    const int i = indexOf(id);
    return i < 0 ? nullptr : &nodes[i];
}

const Node* Graph::find(const std::string& id) const {
    const int i = indexOf(id);
    return i < 0 ? nullptr : &nodes[i];
}

int Graph::indexOf(const std::string& id) const {
    for (size_t i = 0; i < nodes.size(); ++i)
        if (nodes[i].id == id) return static_cast<int>(i);
    return -1;
}

std::string Graph::uniqueId(const std::string& base) const {
    if (indexOf(base) < 0) return base;
    for (int k = 2;; ++k) {
        std::string candidate = base + "_" + std::to_string(k);
        if (indexOf(candidate) < 0) return candidate;
    }
}

const Frame* Graph::findFrame(const std::string& id) const {
    for (const Frame& f : frames)
        if (f.id == id) return &f;
    return nullptr;
}

const Group* Graph::findGroup(const std::string& name) const {
    for (const Group& g : groups)
        if (g.name == name) return &g;
    return nullptr;
}

Group* Graph::findGroup(const std::string& name) {
    return const_cast<Group*>(static_cast<const Graph&>(*this).findGroup(name));
}

int formatVersionNeeded(const Graph& graph, std::string* feature) {
    auto needs = [&](std::string what) {
        if (feature) *feature = std::move(what);
        return 2;
    };
    for (const Group& g : graph.groups)
        if (g.library.empty()) return needs("groups");
    if (!graph.frames.empty()) return needs("frames");
    if (isMeshFile(graph.preview.mesh)) return needs("the preview's mesh is a file");
    if (graph.preview.environment.enabled) return needs("the preview has an environment");
    for (const Node& n : graph.nodes) {
        if (n.mute) return needs("node \"" + n.id + "\" is muted");
        if (!n.frame.empty()) return needs("node \"" + n.id + "\" is in a frame");
        if (n.type == kRerouteType) return needs("node \"" + n.id + "\" is a reroute");
        if (graph.findGroup(n.type)) return needs("node \"" + n.id + "\" is an instance of group \"" + n.type + "\"");
    }
    return 1;
}

bool isMeshFile(const std::string& mesh) {
    const auto& names = meshNames();
    return std::find(names.begin(), names.end(), mesh) == names.end();
}

std::string lowerExtension(const std::string& path) {
    std::string extension = std::filesystem::path(path).extension().string();
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return extension;
}

bool hasMeshFileExtension(const std::string& path) {
    const auto& known = meshFileExtensions();
    return std::find(known.begin(), known.end(), lowerExtension(path)) != known.end();
}

}  // namespace graph
