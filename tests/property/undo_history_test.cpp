// The undo history under random edits: every command kind (add, remove, set and clear inputs,
// link, unlink, settings, moves merged as drags are, preview, shading, grouped steps), with undos
// and redos mixed in so that new edits cut redo branches. Undoing everything must give back the
// original file byte for byte, and redoing everything the final one.
#include <gtest/gtest.h>

#include "graph/commands.h"
#include "graph/json_io.h"
#include "graph/node_registry.h"
#include "property_support.h"
#include "random_graph.h"

namespace {

using proptest::Rng;

class RandomEditor {
public:
    RandomEditor(graph::Graph& g, Rng& rng) : m_graph(g), m_rng(rng) {}

    // One random command, or nullptr when the graph offers nothing for the kind drawn. The steps
    // of a group are all made before it applies, so a group deletes nothing (a later step could
    // name a deleted node; the editor's groups never do).
    graph::CommandPtr command(int depth = 0) {
        size_t kind = m_rng.below(depth == 0 ? 12 : 11);
        if (depth > 0 && kind == 1) kind = 6;
        switch (kind) {
            case 0:
                return add();
            case 1:
                return remove();
            case 2:
                return setInput();
            case 3:
                return connect();
            case 4:
                return disconnect();
            case 5:
                return setting();
            case 6:
                return move();
            case 7:
                return preview();
            case 8:
                return graph::setShading(m_rng.chance(0.5) ? graph::Shading::Vertex : graph::Shading::Fragment);
            case 9:
                return mute();
            case 10:
                return frame();
            default: {
                std::vector<graph::CommandPtr> steps;
                for (size_t k = 1 + m_rng.below(4); k > 0; --k)
                    if (graph::CommandPtr c = command(depth + 1)) steps.push_back(std::move(c));
                return graph::group("random steps", std::move(steps));
            }
        }
    }

private:
    const graph::Node* anyNode() {
        return m_graph.nodes.empty() ? nullptr : &m_graph.nodes[m_rng.below(m_graph.nodes.size())];
    }
    const graph::NodeDefinition* def(const graph::Node& n) { return m_registry.resolve(n); }

    graph::CommandPtr add() {
        const auto& all = m_registry.all();
        const graph::NodeDefinition& d = all[m_rng.below(all.size())];
        graph::Node n;
        n.id = m_graph.uniqueId(d.type);
        n.type = d.type;
        n.pos = {m_rng.uniform(-500, 500), m_rng.uniform(-500, 500)};
        const int index = m_rng.chance(0.5) ? -1 : static_cast<int>(m_rng.below(m_graph.nodes.size() + 1));
        return graph::addNode(std::move(n), index);
    }
    graph::CommandPtr remove() {
        std::vector<std::string> ids;
        for (const graph::Node& n : m_graph.nodes)
            if (m_rng.chance(0.15)) ids.push_back(n.id);
        if (ids.empty()) return nullptr;
        return graph::removeNodes(std::move(ids));
    }
    graph::CommandPtr setInput() {
        const graph::Node* n = anyNode();
        const graph::NodeDefinition* d = n ? def(*n) : nullptr;
        if (!d || d->inputs.empty()) return nullptr;
        const graph::InputDef& in = d->inputs[m_rng.below(d->inputs.size())];
        if (m_rng.chance(0.3)) return graph::setInput(n->id, in.name, std::nullopt);  // back to its default
        graph::Value v = in.defaultValue;
        for (int k = 0; k < v.size; ++k) v.v[static_cast<size_t>(k)] = m_rng.uniform(-2, 2);
        return graph::setInput(n->id, in.name, graph::InputValue(v));
    }
    graph::CommandPtr connect() {
        const graph::Node* from = anyNode();
        const graph::Node* to = anyNode();
        const graph::NodeDefinition* fd = from ? def(*from) : nullptr;
        const graph::NodeDefinition* td = to ? def(*to) : nullptr;
        if (!fd || !td || fd->outputs.empty() || td->inputs.empty()) return nullptr;
        return graph::connect(from->id, fd->outputs[m_rng.below(fd->outputs.size())].name, to->id,
                              td->inputs[m_rng.below(td->inputs.size())].name);
    }
    graph::CommandPtr disconnect() {
        const graph::Node* n = anyNode();
        if (!n) return nullptr;
        for (const auto& [name, value] : n->inputs)
            if (graph::asLink(value)) return graph::disconnect(n->id, name);
        return nullptr;
    }
    graph::CommandPtr setting() {
        const graph::Node* n = anyNode();
        const graph::NodeDefinition* d = n ? def(*n) : nullptr;
        if (!d || d->settings.empty()) return nullptr;
        const graph::SettingDef& s = d->settings[m_rng.below(d->settings.size())];
        if (m_rng.chance(0.3) || s.values.empty()) return graph::setSetting(n->id, s.name, std::nullopt);
        return graph::setSetting(n->id, s.name, graph::Json(s.values[m_rng.below(s.values.size())]));
    }
    graph::CommandPtr move() {
        std::vector<std::string> ids;
        for (const graph::Node& n : m_graph.nodes)
            if (m_rng.chance(0.2)) ids.push_back(n.id);
        if (ids.empty()) return nullptr;
        return graph::moveNodes(std::move(ids), {m_rng.uniform(-50, 50), m_rng.uniform(-50, 50)});
    }
    graph::CommandPtr mute() {  // the saved file changes version with it: 2 while a node is muted
        std::vector<std::string> ids;
        for (const graph::Node& n : m_graph.nodes)
            if (m_rng.chance(0.3)) ids.push_back(n.id);
        if (ids.empty()) return nullptr;
        return graph::setMute(std::move(ids), m_rng.chance(0.7));
    }
    // Frame edits: a new frame of some nodes, or one of an existing frame's (move, edit, delete,
    // membership).
    graph::CommandPtr frame() {
        if (m_graph.frames.empty() || m_rng.chance(0.3)) {
            graph::Frame f;
            f.id = "f" + std::to_string(m_rng.below(1000));
            if (m_graph.findFrame(f.id)) return nullptr;
            f.label = "frame " + f.id;
            f.pos = {m_rng.uniform(-500, 500), m_rng.uniform(-500, 500)};
            f.size = {m_rng.uniform(50, 900), m_rng.uniform(50, 900)};
            std::vector<std::string> members;
            for (const graph::Node& n : m_graph.nodes)
                if (m_rng.chance(0.3)) members.push_back(n.id);
            return graph::addFrame(std::move(f), std::move(members));
        }
        const graph::Frame& f = m_graph.frames[m_rng.below(m_graph.frames.size())];
        switch (m_rng.below(4)) {
            case 0: return graph::moveFrame(f.id, {m_rng.uniform(-50, 50), m_rng.uniform(-50, 50)});
            case 1: {
                graph::Frame edited = f;
                edited.color = {m_rng.uniform(0, 1), m_rng.uniform(0, 1), m_rng.uniform(0, 1)};
                return graph::setFrame(edited);
            }
            case 2: return graph::removeFrame(f.id);
            default: {
                const graph::Node* n = anyNode();
                if (!n) return nullptr;
                return graph::setNodeFrame({n->id}, m_rng.chance(0.5) ? f.id : "");
            }
        }
    }
    graph::CommandPtr preview() {
        graph::Preview p = m_graph.preview;
        p.camera.yaw = m_rng.uniform(-180, 180);
        p.camera.pitch = m_rng.uniform(-80, 80);
        p.mesh = graph::meshNames()[m_rng.below(graph::meshNames().size())];
        return graph::setPreview(p);
    }

    graph::Graph& m_graph;
    Rng& m_rng;
    const graph::NodeRegistry& m_registry = graph::NodeRegistry::builtin();
};

TEST(UndoHistory, UndoingEverythingGivesBackTheOriginalFileAndRedoingTheFinalOne) {
    const int count = proptest::propertyCount();
    for (uint64_t seed = proptest::firstSeed(); seed < proptest::firstSeed() + static_cast<uint64_t>(count); ++seed) {
        proptest::GeneratorOptions options;
        options.maxNodes = 30;
        graph::Graph g = proptest::randomGraph(seed, options);
        proptest::KeepOnFailure keep("undo_history", seed, g);
        const std::string original = graph::serializeGraph(g);
        Rng rng(seed * 7919 + 1);
        RandomEditor editor(g, rng);
        graph::History history;
        size_t commands = 0;
        for (int step = 0; step < 80; ++step) {
            if (rng.chance(0.15)) {
                history.undo(g);
            } else if (rng.chance(0.08)) {
                history.redo(g);
            } else if (graph::CommandPtr c = editor.command()) {
                // Any edit may ask to merge with the last (drags do): merged or not, exactness holds.
                history.execute(g, std::move(c), rng.chance(0.3));
                ++commands;
            }
        }
        // The loop may have ended on undos: the history's far end is what redoing everything gives.
        while (history.redo(g)) {
        }
        const std::string final = graph::serializeGraph(g);
        while (history.undo(g)) {
        }
        ASSERT_EQ(graph::serializeGraph(g), original) << commands << " commands; " << proptest::rerunHint(seed);
        while (history.redo(g)) {
        }
        ASSERT_EQ(graph::serializeGraph(g), final) << commands << " commands; " << proptest::rerunHint(seed);
    }
}

}  // namespace
