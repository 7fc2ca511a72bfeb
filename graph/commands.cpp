// The edit commands: each records what it needs to put the graph back exactly as it was.
#include "graph/commands.h"

#include <algorithm>
#include <cassert>
#include <utility>

#include "graph/groups.h"

namespace graph {

namespace {

class AddNode : public Command {
public:
    AddNode(Node node, int index) : m_node(std::move(node)), m_index(index) {}
    void apply(Graph& g) override {
        assert(g.indexOf(m_node.id) < 0 && "addNode: the id is taken; use Graph::uniqueId()");
        const int at = m_index < 0 || m_index > static_cast<int>(g.nodes.size()) ? static_cast<int>(g.nodes.size()) : m_index;
        g.nodes.insert(g.nodes.begin() + at, m_node);
        m_index = at;
    }
    void revert(Graph& g) override { g.nodes.erase(g.nodes.begin() + m_index); }
    std::string label() const override { return "Add " + m_node.type; }

private:
    Node m_node;
    int m_index;
};

class RemoveNodes : public Command {
public:
    explicit RemoveNodes(std::vector<std::string> ids) : m_ids(std::move(ids)) {}
    void apply(Graph& g) override {
        m_removed.clear();
        m_cutLinks.clear();
        for (size_t i = 0; i < g.nodes.size(); ++i)
            if (std::find(m_ids.begin(), m_ids.end(), g.nodes[i].id) != m_ids.end()) m_removed.emplace_back(i, g.nodes[i]);
        for (auto it = m_removed.rbegin(); it != m_removed.rend(); ++it) g.nodes.erase(g.nodes.begin() + static_cast<long>(it->first));
        for (auto& n : g.nodes)
            for (size_t k = 0; k < n.inputs.size(); ++k) {
                const Link* l = asLink(n.inputs[k].second);
                if (l && std::find(m_ids.begin(), m_ids.end(), l->node) != m_ids.end()) {
                    m_cutLinks.push_back({n.id, k, n.inputs[k]});
                    n.inputs.erase(n.inputs.begin() + static_cast<long>(k));
                    --k;
                }
            }
    }
    void revert(Graph& g) override {
        for (auto& [index, node] : m_removed) g.nodes.insert(g.nodes.begin() + static_cast<long>(index), node);
        for (auto it = m_cutLinks.rbegin(); it != m_cutLinks.rend(); ++it) {
            Node* n = g.find(it->node);
            assert(n && "removeNodes: a linked node vanished between apply and revert");
            n->inputs.insert(n->inputs.begin() + static_cast<long>(it->position), it->input);
        }
    }
    std::string label() const override { return m_ids.size() == 1 ? "Delete node" : "Delete nodes"; }

private:
    struct CutLink {
        std::string node;
        size_t position;
        std::pair<std::string, InputValue> input;
    };
    std::vector<std::string> m_ids;
    std::vector<std::pair<size_t, Node>> m_removed;
    std::vector<CutLink> m_cutLinks;
};

// Shared shape of "set a named entry of a node to a value or clear it", restoring the old entry.
template <typename T, typename Get, typename Set, typename Clear>
class SetEntry : public Command {
public:
    SetEntry(std::string label, std::string node, std::string name, std::optional<T> value, Get get, Set set, Clear clear)
        : m_label(std::move(label)), m_node(std::move(node)), m_name(std::move(name)), m_value(std::move(value)),
          m_get(get), m_set(set), m_clear(clear) {}
    void apply(Graph& g) override {
        Node* n = g.find(m_node);
        assert(n && "set: no such node");
        const T* old = m_get(*n, m_name);
        m_old = old ? std::optional<T>(*old) : std::nullopt;
        m_position = position(*n);
        write(*n, m_value);
    }
    void revert(Graph& g) override {
        Node* n = g.find(m_node);
        assert(n && "set: no such node");
        write(*n, m_old);
        restorePosition(*n);
    }
    std::string label() const override { return m_label; }
    bool mergeWith(const Command& next) override {
        auto* other = dynamic_cast<const SetEntry*>(&next);
        if (!other || other->m_node != m_node || other->m_name != m_name) return false;
        // Only values replacing values (a slider drag): a clear then a set would redo in another
        // entry order than it was done in.
        if (!m_value || !other->m_value) return false;
        m_value = other->m_value;
        return true;
    }

private:
    void write(Node& n, const std::optional<T>& v) {
        if (v) m_set(n, m_name, *v);
        else m_clear(n, m_name);
    }
    // Keep the entry where it was in the file so undo gives byte-identical saves.
    long position(const Node& n) const;
    void restorePosition(Node& n) const;

    std::string m_label, m_node, m_name;
    std::optional<T> m_value, m_old;
    long m_position = -1;
    Get m_get;
    Set m_set;
    Clear m_clear;
};

template <typename Pairs>
long positionIn(const Pairs& pairs, const std::string& name) {
    for (size_t i = 0; i < pairs.size(); ++i)
        if (pairs[i].first == name) return static_cast<long>(i);
    return -1;
}

template <typename Pairs>
void moveTo(Pairs& pairs, const std::string& name, long position) {
    const long now = positionIn(pairs, name);
    if (now < 0 || position < 0 || now == position || position >= static_cast<long>(pairs.size())) return;
    auto entry = pairs[now];
    pairs.erase(pairs.begin() + now);
    pairs.insert(pairs.begin() + position, entry);
}

template <typename T, typename Get, typename Set, typename Clear>
long SetEntry<T, Get, Set, Clear>::position(const Node& n) const {
    return std::is_same_v<T, InputValue> ? positionIn(n.inputs, m_name) : positionIn(n.settings, m_name);
}

template <typename T, typename Get, typename Set, typename Clear>
void SetEntry<T, Get, Set, Clear>::restorePosition(Node& n) const {
    if constexpr (std::is_same_v<T, InputValue>) moveTo(n.inputs, m_name, m_position);
    else moveTo(n.settings, m_name, m_position);
}

template <typename T, typename Get, typename Set, typename Clear>
CommandPtr makeSetEntry(std::string label, std::string node, std::string name, std::optional<T> value, Get get, Set set,
                        Clear clear) {
    return std::make_unique<SetEntry<T, Get, Set, Clear>>(std::move(label), std::move(node), std::move(name),
                                                          std::move(value), get, set, clear);
}

// Positions are restored, not shifted back: pos + d - d is not always pos in floating point, and
// an undone move must leave the file exactly as it was.
class MoveNodes : public Command {
public:
    MoveNodes(std::vector<std::string> ids, std::array<double, 2> delta) : m_ids(std::move(ids)), m_delta(delta) {}
    void apply(Graph& g) override {
        if (m_before.empty()) {  // the first time: where the nodes are, and where they go
            for (const auto& id : m_ids)
                if (const Node* n = g.find(id)) {
                    m_before.emplace_back(id, n->pos);
                    m_after.emplace_back(id, std::array<double, 2>{n->pos[0] + m_delta[0], n->pos[1] + m_delta[1]});
                }
        }
        place(g, m_after);
    }
    void revert(Graph& g) override { place(g, m_before); }
    std::string label() const override { return "Move"; }
    bool mergeWith(const Command& next) override {
        auto* other = dynamic_cast<const MoveNodes*>(&next);
        if (!other || other->m_ids != m_ids) return false;
        m_after = other->m_after;  // from where this move started to where the next one ended
        return true;
    }

private:
    using Positions = std::vector<std::pair<std::string, std::array<double, 2>>>;
    static void place(Graph& g, const Positions& positions) {
        for (const auto& [id, pos] : positions)
            if (Node* n = g.find(id)) n->pos = pos;
    }
    std::vector<std::string> m_ids;
    std::array<double, 2> m_delta;
    Positions m_before, m_after;
};

class SetMute : public Command {
public:
    SetMute(std::vector<std::string> ids, bool mute) : m_ids(std::move(ids)), m_mute(mute) {}
    void apply(Graph& g) override {
        m_before.clear();
        for (const auto& id : m_ids)
            if (Node* n = g.find(id)) {
                m_before.emplace_back(id, n->mute);
                n->mute = m_mute;
            }
    }
    void revert(Graph& g) override {
        for (const auto& [id, mute] : m_before)
            if (Node* n = g.find(id)) n->mute = mute;
    }
    std::string label() const override { return m_mute ? "Mute" : "Unmute"; }

private:
    std::vector<std::string> m_ids;
    bool m_mute;
    std::vector<std::pair<std::string, bool>> m_before;
};

// [SECTION] Frames

// Sets the frame of nodes, remembering each one's before.
class FrameMembers {
public:
    void set(Graph& g, const std::vector<std::string>& ids, const std::string& frame) {
        m_before.clear();
        for (const auto& id : ids)
            if (Node* n = g.find(id)) {
                m_before.emplace_back(id, n->frame);
                n->frame = frame;
            }
    }
    void restore(Graph& g) const {
        for (const auto& [id, frame] : m_before)
            if (Node* n = g.find(id)) n->frame = frame;
    }

private:
    std::vector<std::pair<std::string, std::string>> m_before;
};

class AddFrame : public Command {
public:
    AddFrame(Frame frame, std::vector<std::string> members) : m_frame(std::move(frame)), m_members(std::move(members)) {}
    void apply(Graph& g) override {
        m_added = !g.findFrame(m_frame.id);  // an id taken (by an earlier step of a group): nothing to do
        if (!m_added) return;
        g.frames.push_back(m_frame);
        m_before.set(g, m_members, m_frame.id);
    }
    void revert(Graph& g) override {
        if (!m_added) return;
        m_before.restore(g);
        g.frames.erase(std::find_if(g.frames.begin(), g.frames.end(), [&](const Frame& f) { return f.id == m_frame.id; }));
    }
    std::string label() const override { return "Frame nodes"; }

private:
    Frame m_frame;
    std::vector<std::string> m_members;
    FrameMembers m_before;
    bool m_added = false;
};

class RemoveFrame : public Command {
public:
    explicit RemoveFrame(std::string id) : m_id(std::move(id)) {}
    void apply(Graph& g) override {
        auto it = std::find_if(g.frames.begin(), g.frames.end(), [&](const Frame& f) { return f.id == m_id; });
        m_removed = it != g.frames.end();  // gone already (an earlier step of a group): nothing to do
        if (!m_removed) return;
        m_index = static_cast<size_t>(it - g.frames.begin());
        m_frame = *it;
        g.frames.erase(it);
        std::vector<std::string> members;
        for (const Node& n : g.nodes)
            if (n.frame == m_id) members.push_back(n.id);
        m_before.set(g, members, "");
    }
    void revert(Graph& g) override {
        if (!m_removed) return;
        g.frames.insert(g.frames.begin() + static_cast<long>(m_index), m_frame);
        m_before.restore(g);
    }
    std::string label() const override { return "Delete frame"; }

private:
    std::string m_id;
    bool m_removed = false;
    size_t m_index = 0;
    Frame m_frame;
    FrameMembers m_before;
};

// A frame's label, colour, place or size; a drag or a colour pick merges into one step.
class SetFrame : public Command {
public:
    explicit SetFrame(Frame frame) : m_frame(std::move(frame)) {}
    void apply(Graph& g) override { swap(g); }
    void revert(Graph& g) override { swap(g); }
    std::string label() const override { return "Edit frame"; }
    bool mergeWith(const Command& next) override {
        // Both are applied: this one holds the state before the first, which a merged undo restores.
        auto* other = dynamic_cast<const SetFrame*>(&next);
        return other && other->m_frame.id == m_frame.id;
    }

private:
    // apply and revert are the same exchange: the stored frame for the graph's.
    void swap(Graph& g) {
        for (Frame& f : g.frames)
            if (f.id == m_frame.id) std::swap(f, m_frame);
    }
    Frame m_frame;
};

// Positions are stored, not deltas added and taken away again: undo gives back the same bits.
class MoveFrame : public Command {
public:
    MoveFrame(std::string id, std::array<double, 2> delta) : m_id(std::move(id)), m_delta(delta) {}
    void apply(Graph& g) override {
        if (m_before.empty()) {
            for (const Frame& f : g.frames)
                if (f.id == m_id) record(m_frameKey, f.pos);
            for (const Node& n : g.nodes)
                if (n.frame == m_id) record(n.id, n.pos);
        }
        place(g, m_after);
    }
    void revert(Graph& g) override { place(g, m_before); }
    std::string label() const override { return "Move frame"; }
    bool mergeWith(const Command& next) override {
        auto* other = dynamic_cast<const MoveFrame*>(&next);
        if (!other || other->m_id != m_id || other->m_before.size() != m_before.size()) return false;
        m_after = other->m_after;
        return true;
    }

private:
    using Positions = std::vector<std::pair<std::string, std::array<double, 2>>>;
    void record(const std::string& key, std::array<double, 2> pos) {
        m_before.emplace_back(key, pos);
        m_after.emplace_back(key, std::array<double, 2>{pos[0] + m_delta[0], pos[1] + m_delta[1]});
    }
    void place(Graph& g, const Positions& positions) const {
        for (const auto& [key, pos] : positions) {
            if (key == m_frameKey) {
                for (Frame& f : g.frames)
                    if (f.id == m_id) f.pos = pos;
            } else if (Node* n = g.find(key)) {
                n->pos = pos;
            }
        }
    }
    const std::string m_frameKey = std::string(1, '\0');  // no node id is empty
    std::string m_id;
    std::array<double, 2> m_delta;
    Positions m_before, m_after;
};

class SetNodeFrame : public Command {
public:
    SetNodeFrame(std::vector<std::string> ids, std::string frame) : m_ids(std::move(ids)), m_frame(std::move(frame)) {}
    void apply(Graph& g) override { m_before.set(g, m_ids, m_frame); }
    void revert(Graph& g) override { m_before.restore(g); }
    std::string label() const override { return m_frame.empty() ? "Take out of frame" : "Put in frame"; }

private:
    std::vector<std::string> m_ids;
    std::string m_frame;
    FrameMembers m_before;
};

template <typename T>
class SetGraphField : public Command {
public:
    SetGraphField(std::string label, T Graph::*field, T value) : m_label(std::move(label)), m_field(field), m_value(std::move(value)) {}
    void apply(Graph& g) override {
        m_old = g.*m_field;
        g.*m_field = m_value;
    }
    void revert(Graph& g) override { g.*m_field = m_old; }
    std::string label() const override { return m_label; }
    bool mergeWith(const Command& next) override {
        auto* other = dynamic_cast<const SetGraphField*>(&next);
        if (!other || other->m_field != m_field) return false;
        m_value = other->m_value;
        return true;
    }

private:
    std::string m_label;
    T Graph::*m_field;
    T m_value, m_old;
};

class Compound : public Command {
public:
    Compound(std::string label, std::vector<CommandPtr> commands) : m_label(std::move(label)), m_commands(std::move(commands)) {}
    void apply(Graph& g) override {
        for (auto& c : m_commands) c->apply(g);
    }
    void revert(Graph& g) override {
        for (auto it = m_commands.rbegin(); it != m_commands.rend(); ++it) (*it)->revert(g);
    }
    std::string label() const override { return m_label; }
    // It goes on as its last step does: a duplicate's grab moves join the duplicate (Shift+D).
    bool mergeWith(const Command& next) override { return !m_commands.empty() && m_commands.back()->mergeWith(next); }

private:
    std::string m_label;
    std::vector<CommandPtr> m_commands;
};

class InGroup : public Command {
public:
    InGroup(std::string group, CommandPtr command) : m_group(std::move(group)), m_command(std::move(command)) {}
    // An edit makes a library group the file's own (saved with it, over the library's).
    void apply(Graph& g) override {
        Group* group = g.findGroup(m_group);
        m_applied = group != nullptr;  // a group gone before the edit arrived: nothing to do
        if (!m_applied) return;
        m_before = *group;
        makeGroupLocal(*group, g);
        onBody(g, [&](Graph& body) { m_command->apply(body); });
    }
    void revert(Graph& g) override {
        Group* group = g.findGroup(m_group);
        if (!m_applied || !group) return;
        onBody(g, [&](Graph& body) { m_command->revert(body); });
        *group = m_before;  // its library and file settings too (makeGroupLocal() may have changed them)
    }
    std::string label() const override { return m_command->label() + " in " + m_group; }
    bool mergeWith(const Command& next) override {
        auto* other = dynamic_cast<const InGroup*>(&next);
        return other && other->m_group == m_group && m_command->mergeWith(*other->m_command);
    }

private:
    // The group's nodes lent to a graph of their own for `edit`, then given back.
    template <typename Edit>
    void onBody(Graph& g, Edit edit) {
        Group* group = g.findGroup(m_group);
        Graph body;
        body.baseDir = g.baseDir;
        body.nodes = std::move(group->nodes);
        edit(body);
        group->nodes = std::move(body.nodes);
    }

    std::string m_group;
    CommandPtr m_command;
    bool m_applied = false;
    Group m_before;  // the group before the edit: its library and file settings
};

const InputValue* getInput(const Node& n, const std::string& name) { return n.input(name); }
void putInput(Node& n, const std::string& name, const InputValue& v) { n.setInput(name, v); }
void dropInput(Node& n, const std::string& name) { n.clearInput(name); }
const Json* getSetting(const Node& n, const std::string& name) { return n.setting(name); }
void putSetting(Node& n, const std::string& name, const Json& v) { n.setSetting(name, v); }
void dropSetting(Node& n, const std::string& name) { n.clearSetting(name); }

}  // namespace

CommandPtr addNode(Node node, int index) { return std::make_unique<AddNode>(std::move(node), index); }
CommandPtr removeNodes(std::vector<std::string> ids) { return std::make_unique<RemoveNodes>(std::move(ids)); }

CommandPtr setInput(std::string node, std::string input, std::optional<InputValue> value) {
    std::string label = value && asLink(*value) ? "Connect" : value ? "Set " + input : "Reset " + input;
    return makeSetEntry<InputValue>(std::move(label), std::move(node), std::move(input), std::move(value), getInput,
                                    putInput, dropInput);
}

CommandPtr connect(std::string fromNode, std::string fromOutput, std::string toNode, std::string toInput) {
    return setInput(std::move(toNode), std::move(toInput), InputValue(Link{std::move(fromNode), std::move(fromOutput)}));
}

CommandPtr disconnect(std::string node, std::string input) { return setInput(std::move(node), std::move(input), std::nullopt); }

CommandPtr setSetting(std::string node, std::string name, std::optional<Json> value) {
    std::string label = "Set " + name;
    return makeSetEntry<Json>(std::move(label), std::move(node), std::move(name), std::move(value), getSetting, putSetting,
                              dropSetting);
}

CommandPtr setMute(std::vector<std::string> ids, bool mute) { return std::make_unique<SetMute>(std::move(ids), mute); }

CommandPtr moveNodes(std::vector<std::string> ids, std::array<double, 2> delta) {
    return std::make_unique<MoveNodes>(std::move(ids), delta);
}

CommandPtr addFrame(Frame frame, std::vector<std::string> members) {
    return std::make_unique<AddFrame>(std::move(frame), std::move(members));
}
CommandPtr removeFrame(std::string id) { return std::make_unique<RemoveFrame>(std::move(id)); }
CommandPtr setFrame(Frame frame) { return std::make_unique<SetFrame>(std::move(frame)); }
CommandPtr moveFrame(std::string id, std::array<double, 2> delta) { return std::make_unique<MoveFrame>(std::move(id), delta); }
CommandPtr setNodeFrame(std::vector<std::string> ids, std::string frame) {
    return std::make_unique<SetNodeFrame>(std::move(ids), std::move(frame));
}

CommandPtr setPreview(Preview preview) {
    return std::make_unique<SetGraphField<Preview>>("Preview settings", &Graph::preview, std::move(preview));
}

CommandPtr setShading(Shading shading) {
    return std::make_unique<SetGraphField<Shading>>("Shading mode", &Graph::shading, shading);
}

CommandPtr setNodesAndGroups(std::string label, std::vector<Node> nodes, std::vector<Group> groups) {
    std::vector<CommandPtr> both;
    both.push_back(std::make_unique<SetGraphField<std::vector<Node>>>(label, &Graph::nodes, std::move(nodes)));
    both.push_back(std::make_unique<SetGraphField<std::vector<Group>>>(label, &Graph::groups, std::move(groups)));
    return std::make_unique<Compound>(std::move(label), std::move(both));
}

CommandPtr inGroup(std::string group, CommandPtr command) {
    return std::make_unique<InGroup>(std::move(group), std::move(command));
}

CommandPtr group(std::string label, std::vector<CommandPtr> commands) {
    return std::make_unique<Compound>(std::move(label), std::move(commands));
}

void History::execute(Graph& graph, CommandPtr command, bool merge) {
    command->apply(graph);
    ++m_revision;
    m_undone.clear();
    if (merge && !m_done.empty() && m_done.back().command->mergeWith(*command)) {
        m_done.back().id = m_nextId++;  // the merged command ends in a new state
        return;
    }
    m_done.push_back({std::move(command), m_nextId++});
}

bool History::undo(Graph& graph) {
    if (m_done.empty()) return false;
    m_done.back().command->revert(graph);
    m_undone.push_back(std::move(m_done.back()));
    m_done.pop_back();
    ++m_revision;
    return true;
}

bool History::redo(Graph& graph) {
    if (m_undone.empty()) return false;
    m_undone.back().command->apply(graph);
    m_done.push_back(std::move(m_undone.back()));
    m_undone.pop_back();
    ++m_revision;
    return true;
}

std::string History::undoLabel() const { return m_done.empty() ? "" : m_done.back().command->label(); }
std::string History::redoLabel() const { return m_undone.empty() ? "" : m_undone.back().command->label(); }

void History::clear() {
    m_done.clear();
    m_undone.clear();
    m_cleanState = 0;
}

}  // namespace graph
