// The interface of the group being edited (entered with Tab, no node selected): its inputs and
// outputs with name, type, default and UI range; reordered, added and removed. Each change is one
// command (graph::editGroupInterface) that every instance and link follows.
#pragma once

#include <string>

#include "graph/commands.h"
#include "graph/graph.h"

namespace editor {

class GroupInterfaceEditor {
public:
    // Draws `group`'s interface; returns the user's edit as a command, or null.
    graph::CommandPtr draw(const graph::Graph& graph, const graph::Group& group);

private:
    graph::CommandPtr drawSide(const graph::Graph& graph, const graph::Group& group, bool inputs);
};

}  // namespace editor
