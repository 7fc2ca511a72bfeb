// Autosave to the recovery file and reading it back.
#include "editor/recovery.h"

#include <fstream>
#include <sstream>

#include "graph/json_io.h"

namespace editor {

Recovery::Recovery(std::filesystem::path configDir, double interval)
    : m_file(std::move(configDir) / "recovery.json"), m_interval(interval) {}

void Recovery::tick(const Document& document, double seconds) {
    if (!document.dirty()) {
        m_dirtyTime = 0.0;
        return;
    }
    m_dirtyTime += seconds;
    if (m_dirtyTime < m_interval || document.revision() == m_writtenRevision) return;
    m_dirtyTime = 0.0;
    m_writtenRevision = document.revision();
    // A plain graph file (the loader refuses unknown keys), its original path in a file beside it.
    std::error_code ec;
    std::filesystem::create_directories(m_file.parent_path(), ec);
    graph::writeFileAtomically(m_file.string() + ".path", document.path().string(), nullptr);
    graph::writeFileAtomically(m_file, graph::serializeGraph(document.graph()), nullptr);
}

void Recovery::discard() {
    std::error_code ec;
    std::filesystem::remove(m_file, ec);
    std::filesystem::remove(m_file.string() + ".path", ec);
    m_writtenRevision = ~0ull;
    m_dirtyTime = 0.0;
}

std::optional<RecoveredGraph> Recovery::pending() const {
    std::ifstream in(m_file, std::ios::binary);
    if (!in) return std::nullopt;
    std::stringstream text;
    text << in.rdbuf();
    std::string original;
    std::ifstream pathFile(m_file.string() + ".path");
    std::getline(pathFile, original);
    const std::filesystem::path originalPath = original;
    graph::LoadResult loaded = graph::parseGraph(text.str(), m_file.string(),
                                                 original.empty() ? std::filesystem::current_path() : originalPath.parent_path());
    if (!loaded.ok()) return std::nullopt;
    return RecoveredGraph{std::move(loaded.graph), originalPath};
}

}  // namespace editor
