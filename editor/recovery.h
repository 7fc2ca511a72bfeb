// Crash recovery: while the document has unsaved changes it is written every ~30 s of dirty time
// to <config>/recovery.json; a clean exit (or a save) removes it, so finding one at start-up means
// the last session ended without saving, and the editor offers to restore it. When the config
// folder cannot take the file (a full disk), a second folder on another file system (the system's
// temporary folder) takes it, and when neither can, error() says so for the editor to show.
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
    // `fallbackDir` "" means a folder of this user and config folder in the system's temporary one.
    explicit Recovery(std::filesystem::path configDir, double interval = 30.0, std::filesystem::path fallbackDir = {});

    // Call every frame with the time step; writes the recovery file when due.
    void tick(const Document& document, double seconds);
    // Removes the recovery files (after a save, or on a clean exit).
    void discard();
    // What a previous session left behind, if anything (the newer of the two places).
    std::optional<RecoveredGraph> pending() const;
    const std::filesystem::path& file() const { return m_file; }
    // Why the last autosave could be written nowhere; "" when it was written (or none was due).
    const std::string& error() const { return m_error; }

private:
    bool write(const std::filesystem::path& file, const Document& document, std::string* error) const;

    std::filesystem::path m_file;
    std::filesystem::path m_fallback;
    double m_interval;
    double m_dirtyTime = 0.0;
    unsigned long long m_writtenRevision = ~0ull;
    std::string m_error;
};

}  // namespace editor
