// Per-node preview thumbnails: the graph cut at each node's first output, rendered small on the
// preview mesh by the RenderWorker (one shared program, one batch; see thumbnail_plan.h), keyed by
// what they show so that an unchanged node is not redrawn.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>

#include <imgui.h>

#include "editor/display_texture.h"
#include "editor/document.h"
#include "editor/node_layout.h"
#include "editor/render_worker.h"
#include "graph/node_registry.h"

namespace editor {

class Thumbnails {
public:
    // `worker` outlives it; needs the window's GL context for its whole life.
    explicit Thumbnails(RenderWorker& worker) : m_worker(worker), m_atlas(static_cast<int>(kThumbnailSize)) {}

    // Takes finished thumbnails, and asks for those of the nodes `wanted` says yes to that are
    // out of date (the worker renders them after the preview, in one batch). `preview`:
    // the preview's program for this revision of the document, if it has one (see thumbnail_plan.h);
    // `evaluation` the live evaluator's plan of it, which draws the batch while that program is
    // not built yet.
    // `time`: the seconds the thumbnails of nodes that read time are drawn at (a change redraws
    // only those, once the batch on its way is in: a batch is never dropped for a newer time).
    void update(const Document& document, const graph::NodeRegistry& registry,
                const std::function<bool(const std::string&)>& wanted, const codegen::Program* preview,
                std::shared_ptr<const codegen::PassPlan> evaluation = nullptr, double time = 0.0) {
        update(document.graph(), document.revision(), document.generation(), registry, wanted, preview, std::move(evaluation), time);
    }
    // The same for a graph the preview shows in the document's place (inside a group, the
    // document with the entered instances dissolved): `revision` changes whenever it does, and
    // `generation` is the document's.
    void update(const graph::Graph& graph, unsigned long long revision, unsigned long long generation,
                const graph::NodeRegistry& registry, const std::function<bool(const std::string&)>& wanted,
                const codegen::Program* preview, std::shared_ptr<const codegen::PassPlan> evaluation, double time = 0.0);
    // The node's thumbnail, or none if it has none yet (or its cut graph does not compile).
    AtlasImage get(const std::string& node) const;
    // Thumbnails asked for by a change (not by the clock: an animation's next step) and not
    // received yet.
    bool rendering() const;

private:
    struct Entry {
        std::string key;        // what its picture depends on: changes when the picture would
        std::string postedKey;  // the key of the last request
        std::string shownKey;   // the key of the picture on show
        unsigned long long postedTicket = 0;
        unsigned long long shownTicket = 0;
        int cell = -1;        // in m_atlas, once it has a picture
        bool ok = false;      // the cut graph generates and its last render succeeded
        bool wanted = false;  // on screen with its thumbnail on, at the last plan
    };
    // Its picture is not its key's, and no batch on its way has it.
    static bool orphaned(const Entry& entry);
    // Any thumbnail asked for and not received yet.
    bool inFlight() const;
    void erase(std::map<std::string, Entry>::iterator entry);

    RenderWorker& m_worker;
    ThumbnailAtlas m_atlas;
    std::map<std::string, Entry> m_entries;
    unsigned long long m_revision = ~0ull;
    unsigned long long m_generation = 0;   // Document::generation() the entries belong to
    unsigned long long m_lastPosted = 0;   // the newest ticket asked for
    unsigned long long m_clockTicket = 0;  // the newest batch asked for by a new time alone
    unsigned long long m_staleBefore = 0;  // results of older tickets are the previous document's
    std::string m_shown;  // the ids wanted at m_revision
    double m_time = 0.0;  // the time the keys were made at
};

}  // namespace editor
