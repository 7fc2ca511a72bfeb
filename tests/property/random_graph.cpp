// The random graph generator. Port types are worked out as validateGraph does (a generic port
// takes the widest of its generic inputs); a disagreement shows up as a failed validation.
#include "tests/property/random_graph.h"

#include <algorithm>

#include "graph/node_registry.h"
#include "graph/validate.h"

namespace proptest {

using namespace graph;

uint64_t Rng::next() {
    uint64_t z = (m_state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

namespace {

// Valid GLSL for custom nodes: several ports, in/out qualifiers, comments that hide parentheses.
const char* const kCustomCode[] = {
    "void f(float a, vec2 b, out vec4 c) {\n    c = vec4(b, a, 1.0);\n}\n",
    "void blend(vec3 x, vec3 y, float t, out vec3 r, out float l) {\n    r = mix(x, y, t);\n    l = length(r);\n}\n",
    "// swizzle (keeps xy)\nvoid g(in vec4 p, out vec2 q) { q = p.xy * 2.0; /* ) } */ }\n",
    "void wave(vec2 uv, float k, out float h) { h = 0.5 + 0.5 * sin(k * uv.x) * cos(k * uv.y); }\n",
};

const std::string kTextures[] = {"textures/checker.png", "textures/diffuse.png", "textures/brick_height.png"};

// Pieces hostile ids are made of: GLSL syntax, comment and preprocessor markers, reserved names,
// names the generator itself uses, non-ASCII text and control characters.
const std::vector<std::string>& hostileIdPieces() {
    static const std::vector<std::string> pieces = {"\n",
                                                    "\r\n",
                                                    "\t",
                                                    " ",
                                                    "*/",
                                                    "/*",
                                                    "//",
                                                    "#define X 1\n",
                                                    "#version 450\n",
                                                    "\"",
                                                    "'",
                                                    "\\",
                                                    "\\n",
                                                    ";",
                                                    "{",
                                                    "}",
                                                    "(",
                                                    ")",
                                                    ".",
                                                    "..",
                                                    ",",
                                                    "=",
                                                    "+",
                                                    "-",
                                                    "gl_x",
                                                    "gl_Position",
                                                    "gl_FragColor",
                                                    "__",
                                                    "_",
                                                    "___x",
                                                    "main",
                                                    "sg_texcoord",
                                                    "u_out_color",
                                                    "n_out_value",
                                                    "frag_color",
                                                    "uniform",
                                                    "void",
                                                    "float",
                                                    "vec3",
                                                    "1",
                                                    "9abc",
                                                    "\xc3\xa9",
                                                    "\xe6\x97\xa5\xe6\x9c\xac",
                                                    "\xf0\x9f\x99\x82",
                                                    "\xe2\x80\xae",
                                                    std::string(1, '\0'),
                                                    "\x01",
                                                    "\x7f",
                                                    "{{a}}",
                                                    "{{@texcoord}}",
                                                    "$type",
                                                    "@normal",
                                                    "%s",
                                                    "</script>"};
    return pieces;
}

// Whether a node's GLSL has a loop (light loops of the shading nodes, octaves, cell searches).
bool hasLoop(const NodeDefinition& def) { return def.glsl.find("for (") != std::string::npos; }

struct Source {
    size_t node;
    std::string output;
    ValueType type;
};

class Generator {
public:
    Generator(uint64_t seed, const GeneratorOptions& options) : m_seed(seed), m_rng(seed), m_options(options) {}

    Graph run() {
        m_graph.baseDir = std::filesystem::path(SHADEGRAPH_SOURCE_DIR) / "examples";
        m_graph.name = m_options.hostileIds ? hostileId(m_rng) : "random graph";
        m_graph.shading = m_rng.chance(0.25) ? Shading::Vertex : Shading::Fragment;
        preview(m_graph.preview);
        std::vector<const NodeDefinition*> types;
        for (const auto& d : m_registry.all())
            if (!d.isOutput && (m_options.customNodes || !d.portsFromCode) &&
                std::find(m_options.excludedTypes.begin(), m_options.excludedTypes.end(), d.type) ==
                    m_options.excludedTypes.end())
                types.push_back(&d);
        const size_t count = 1 + m_rng.below(static_cast<size_t>(std::max(1, m_options.maxNodes)));
        for (size_t i = 0; i < count; ++i) {
            const NodeDefinition* def = types[m_rng.below(types.size())];
            if (def->type == "texture" && m_textures >= m_options.maxTextures) def = m_registry.find("noise");
            if (hasLoop(*def) && m_totalLoops >= m_options.maxLoops) def = m_registry.find("noise");
            addNode(*def);
        }
        gatherAndOutput();
        if (m_options.muteChance > 0.0) {
            Rng mutes(m_seed ^ 0x6d75746564ull);
            for (Node& n : m_graph.nodes)
                if (n.type != "output" && mutes.chance(m_options.muteChance)) n.mute = true;
        }
        return std::move(m_graph);
    }

private:
    std::string newId(const std::string& type) {
        while (true) {
            std::string id =
                m_options.hostileIds ? hostileId(m_rng) : type + "_" + std::to_string(m_graph.nodes.size());
            if (!id.empty() && !m_graph.find(id)) return id;
        }
    }

    double number() {
        switch (m_rng.below(7)) {
            case 0:
                return static_cast<double>(static_cast<int>(m_rng.below(21)) - 10);
            case 1:
                return m_rng.uniform(0.0, 1.0);
            case 2:
                return m_rng.uniform(-100.0, 100.0);
            case 3:
                return m_rng.uniform(-1e-6, 1e-6);
            case 4:
                return m_rng.uniform(-1e6, 1e6);
            case 5:
                return m_rng.uniform(-3.4e38, 3.4e38);  // near the 32-bit float limit that validation enforces
            default:
                return 0.5;
        }
    }

    Value constant(int size) {
        Value v;
        v.size = size;
        for (int c = 0; c < size; ++c) v.v[c] = number();
        return v;
    }

    Vec3d vec3(double lo, double hi) { return {m_rng.uniform(lo, hi), m_rng.uniform(lo, hi), m_rng.uniform(lo, hi)}; }

    void preview(Preview& p) {
        p.mesh = meshNames()[m_rng.below(meshNames().size())];
        p.detail = m_rng.chance(0.2) ? "coarse" : "fine";
        p.camera.yaw = m_rng.uniform(-180, 180);
        p.camera.pitch = m_rng.uniform(-80, 80);
        p.camera.distance = m_rng.uniform(2, 8);
        p.camera.fov = m_rng.uniform(20, 90);
        p.lights.clear();
        const size_t lights = m_rng.below(5);
        for (size_t i = 0; i < lights; ++i) {
            Light l;
            l.type = static_cast<LightType>(m_rng.below(3));
            l.position = vec3(-5, 5);
            l.direction = vec3(-1, 1);
            l.color = vec3(0, 1);
            l.intensity = m_rng.uniform(0, 2);
            if (m_rng.chance(0.3)) l.attenuation = {1.0, m_rng.uniform(0, 0.5), m_rng.uniform(0, 0.1)};
            l.spotAngle = m_rng.uniform(5, 60);
            l.spotBlend = m_rng.uniform(0, 1);
            p.lights.push_back(l);
        }
        p.background = vec3(0, 1);
        if (m_rng.chance(0.3)) {
            p.model.scale = vec3(0.5, 2);
            p.model.rotation = vec3(-90, 90);
        }
    }

    // An output of an earlier node that coerces into `want` (any type when `want` is unset: a
    // generic input widens to its widest source). Prefers outputs nothing reads yet.
    std::optional<Source> pickSource(std::optional<ValueType> want, int maxLoops = -1, size_t copies = 1) {
        std::vector<const Source*> fits, unused;
        for (const auto& s : m_sources) {
            if (want && !canCoerce(s.type, *want)) continue;
            if (maxLoops >= 0 && static_cast<int>(copies) * loopsUpstream(s.node) > maxLoops) continue;
            fits.push_back(&s);
            if (!m_used[s.node]) unused.push_back(&s);
        }
        if (fits.empty()) return std::nullopt;
        const auto& from = !unused.empty() && m_rng.chance(0.7) ? unused : fits;
        return *from[m_rng.below(from.size())];
    }

    // Loops the GLSL of node i and everything it depends on bring into the shader.
    int loopsUpstream(size_t i) const {
        std::vector<bool> seen(m_graph.nodes.size(), false);
        std::vector<size_t> stack{i};
        seen[i] = true;
        int loops = 0;
        while (!stack.empty()) {
            const size_t k = stack.back();
            stack.pop_back();
            loops += m_loops[k];
            for (size_t src : m_links[k])
                if (!seen[src]) {
                    seen[src] = true;
                    stack.push_back(src);
                }
        }
        return loops;
    }

    void addNode(const NodeDefinition& base) {
        Node n;
        n.id = newId(base.type);
        n.type = base.type;
        n.pos = {std::floor(m_rng.uniform(-2000, 2000)), m_rng.chance(0.5) ? m_rng.uniform(-2000, 2000) : 0.0};
        for (const auto& s : base.settings) {
            if (s.kind == SettingDef::Kind::Enum && m_rng.chance(0.7))
                n.setSetting(s.name, s.values[m_rng.below(s.values.size())]);
            if (s.kind == SettingDef::Kind::File) {
                const std::string& file = kTextures[m_rng.below(std::size(kTextures))];
                n.setSetting(s.name, m_rng.chance(0.5) ? file : (m_graph.baseDir / file).string());
            }
            if (s.kind == SettingDef::Kind::String && s.name == "code" && m_rng.chance(0.8))
                n.setSetting(s.name, kCustomCode[m_rng.below(std::size(kCustomCode))]);
        }
        const NodeDefinition* def = m_registry.resolve(n);
        if (def->type == "texture") ++m_textures;
        int loops = hasLoop(*def) ? 1 : 0;
        std::vector<size_t> links;

        int generic = 1;
        for (const auto& in : def->inputs) {
            const bool isGeneric = in.type.kind == PortType::Kind::Generic;
            const std::optional<ValueType> want =
                isGeneric ? std::nullopt : std::optional(resolveSettingType(n, *def, in.type));
            ValueType source = in.contextDefault.empty() ? *typeWithComponents(in.defaultValue.size)
                                                         : findContextValue(in.contextDefault)->type;
            const double roll = m_rng.unit();
            if (roll < 0.55) {
                // A function input's subgraph is compiled once per sample, and the driver inlines each.
                const int budget = in.isFunction() ? m_options.maxLoops - m_totalLoops - loops : -1;
                if (auto s = pickSource(want, budget, in.samples.size())) {
                    n.setInput(in.name, Link{m_graph.nodes[s->node].id, s->output});
                    m_used[s->node] = true;
                    source = s->type;
                    links.push_back(s->node);
                    if (in.isFunction()) loops += static_cast<int>(in.samples.size()) * loopsUpstream(s->node);
                }
            } else if (roll < 0.8) {
                const int size = isGeneric ? 1 + static_cast<int>(m_rng.below(4)) : componentCount(*want);
                n.setInput(in.name, constant(size));
                source = *typeWithComponents(size);
            }
            if (isGeneric) generic = std::max(generic, componentCount(source));
        }
        const size_t index = m_graph.nodes.size();
        for (const auto& out : def->outputs) {
            const ValueType t = out.type.kind == PortType::Kind::Generic ? *typeWithComponents(generic)
                                                                         : resolveSettingType(n, *def, out.type);
            m_sources.push_back({index, out.name, t});
        }
        m_graph.nodes.push_back(std::move(n));
        m_used.push_back(false);
        m_loops.push_back(loops);
        m_links.push_back(std::move(links));
        m_totalLoops += loops;
    }

    // Every output-less-read node joins the colour through adds, so that all of them are emitted.
    void gatherAndOutput() {
        std::vector<Source> leaves;
        for (size_t i = 0; i < m_graph.nodes.size(); ++i) {
            if (m_used[i]) continue;
            auto s = std::find_if(m_sources.begin(), m_sources.end(), [&](const Source& x) { return x.node == i; });
            if (s != m_sources.end()) leaves.push_back(*s);
        }
        std::optional<Source> color = leaves.empty() ? pickSource(std::nullopt) : std::optional(leaves.front());
        for (size_t k = 1; k < leaves.size(); ++k) {
            Node add;
            add.id = newId("gather");
            add.type = "add";
            add.setInput("a", Link{m_graph.nodes[color->node].id, color->output});
            add.setInput("b", Link{m_graph.nodes[leaves[k].node].id, leaves[k].output});
            const ValueType t = std::max(color->type, leaves[k].type);
            m_graph.nodes.push_back(std::move(add));
            m_used.push_back(false);
            m_loops.push_back(0);
            m_links.push_back({color->node, leaves[k].node});
            color = Source{m_graph.nodes.size() - 1, "value", t};
        }
        Node out;
        out.id = newId("out");
        out.type = "output";
        if (color) out.setInput("color", Link{m_graph.nodes[color->node].id, color->output});
        if (m_rng.chance(0.3))
            if (auto alpha = pickSource(ValueType::Float))
                out.setInput("alpha", Link{m_graph.nodes[alpha->node].id, alpha->output});
        // The output node stands anywhere in the file, not only last.
        const size_t at = m_rng.below(m_graph.nodes.size() + 1);
        m_graph.nodes.insert(m_graph.nodes.begin() + static_cast<long>(at), std::move(out));
    }

    uint64_t m_seed;
    Rng m_rng;
    GeneratorOptions m_options;
    const NodeRegistry& m_registry = NodeRegistry::builtin();
    Graph m_graph;
    std::vector<Source> m_sources;
    std::vector<bool> m_used;
    std::vector<int> m_loops;                  // per node: loops its GLSL adds (a function input's, times its samples)
    std::vector<std::vector<size_t>> m_links;  // per node: the nodes its inputs link to
    int m_totalLoops = 0;
    int m_textures = 0;
};

}  // namespace

std::string hostileId(Rng& rng) {
    const auto& pieces = hostileIdPieces();
    std::string id;
    if (rng.chance(0.05)) id = std::string(2000 + rng.below(3000), "ab_"[rng.below(3)]);  // very long
    const size_t n = 1 + rng.below(5);
    for (size_t k = 0; k < n; ++k) id += pieces[rng.below(pieces.size())];
    return id;
}

Graph randomGraph(uint64_t seed, const GeneratorOptions& options) { return Generator(seed, options).run(); }

}  // namespace proptest
