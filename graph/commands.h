// Edit operations on a graph as undoable commands, and the undo/redo history the editor drives.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "graph/graph.h"

namespace graph {

class Command {
public:
    virtual ~Command() = default;
    virtual void apply(Graph& graph) = 0;
    virtual void revert(Graph& graph) = 0;
    virtual std::string label() const = 0;
    // Absorb `next` (the same edit continued, e.g. a slider drag) into this command.
    virtual bool mergeWith(const Command& /*next*/) { return false; }
};

using CommandPtr = std::unique_ptr<Command>;

// Adds `node` (its id must be unused) at the end, or at `index`.
CommandPtr addNode(Node node, int index = -1);
// Removes nodes and every link into the rest of the graph that came from them.
CommandPtr removeNodes(std::vector<std::string> ids);
// Sets an input to a constant or a link; nothing restores the definition's default.
CommandPtr setInput(std::string node, std::string input, std::optional<InputValue> value);
CommandPtr connect(std::string fromNode, std::string fromOutput, std::string toNode, std::string toInput);
CommandPtr disconnect(std::string node, std::string input);
// Sets a setting; nothing restores its default.
CommandPtr setSetting(std::string node, std::string name, std::optional<Json> value);
CommandPtr moveNodes(std::vector<std::string> ids, std::array<double, 2> delta);
// Mutes or unmutes nodes (a muted node passes its inputs on: format version 2).
CommandPtr setMute(std::vector<std::string> ids, bool mute);
// Frames (format version 2): a new frame holding `members`; a frame deleted (its nodes stay, in no
// frame); its label, colour, place or size set (by id); moved with its nodes; nodes put in a frame
// (or "" for none).
CommandPtr addFrame(Frame frame, std::vector<std::string> members);
CommandPtr removeFrame(std::string id);
CommandPtr setFrame(Frame frame);
CommandPtr moveFrame(std::string id, std::array<double, 2> delta);
CommandPtr setNodeFrame(std::vector<std::string> ids, std::string frame);
CommandPtr setPreview(Preview preview);
CommandPtr setShading(Shading shading);
// The graph's nodes and groups replaced at once (grouping and ungrouping, graph/group_edit.h).
CommandPtr setNodesAndGroups(std::string label, std::vector<Node> nodes, std::vector<Group> groups);
// `command` applied to the nodes of group `group` (as a graph of their own) instead of the
// graph's: how the editor edits inside a group. Every instance shows the change.
CommandPtr inGroup(std::string group, CommandPtr command);
// Several commands as one undo step (paste, duplicate). A command merged into it (History's
// merge) joins its last one, if that one takes it: a duplicate ending in a move of its nodes
// takes a grab's moves, and the duplicate and its placing undo together.
CommandPtr group(std::string label, std::vector<CommandPtr> commands);

class History {
public:
    // Applies `command` and records it. With `merge`, a command that continues the last one
    // (same kind, same target) joins it, so a whole drag undoes in one step.
    void execute(Graph& graph, CommandPtr command, bool merge = false);
    bool undo(Graph& graph);
    bool redo(Graph& graph);
    bool canUndo() const { return !m_done.empty(); }
    bool canRedo() const { return !m_undone.empty(); }
    std::string undoLabel() const;
    std::string redoLabel() const;
    void clear();
    // Bumped on every change, undo and redo included: "something to redraw".
    unsigned revision() const { return m_revision; }
    // Marks the current state as saved; isClean() tells whether undo/redo/edits left it there,
    // so undoing back to the save clears a dirty marker.
    void markClean() { m_cleanState = state(); }
    void markDirty() { m_cleanState = ~0ull; }  // e.g. recovered work that was never saved
    bool isClean() const { return state() == m_cleanState; }

private:
    struct Entry {
        CommandPtr command;
        unsigned long long id;  // names the state after the command; 0 is the empty history
    };
    unsigned long long state() const { return m_done.empty() ? 0 : m_done.back().id; }

    std::vector<Entry> m_done;
    std::vector<Entry> m_undone;
    unsigned m_revision = 0;
    unsigned long long m_nextId = 1;
    unsigned long long m_cleanState = 0;
};

}  // namespace graph
