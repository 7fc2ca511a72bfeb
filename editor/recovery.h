// Crash recovery: while the document has unsaved changes it is written every ~30 s of dirty time
// to <config>/recovery.json; a clean exit (or a save) removes it, so finding one at start-up means
// the last session ended without saving, and the editor offers to restore it.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "editor/document.h"

namespace editor {

struct RecoveredGraph {
    graph::Graph graph;
    std::filesystem::path originalPath;  // "" for an untitled document
};

class Recovery {
public:
    explicit Recovery(std::filesystem::path configDir, double interval = 30.0);

    // Call every frame with the time step; writes the recovery file when due.
    void tick(const Document& document, double seconds);
    // Removes the recovery file (after a save, or on a clean exit).
    void discard();
    // What a previous session left behind, if anything.
    std::optional<RecoveredGraph> pending() const;
    const std::filesystem::path& file() const { return m_file; }

private:
    std::filesystem::path m_file;
    double m_interval;
    double m_dirtyTime = 0.0;
    unsigned long long m_writtenRevision = ~0ull;
};

}  // namespace editor
