// Autosave to the recovery file (or its fallback) and reading it back.
#include "editor/recovery.h"

#include <unistd.h>

#include <fstream>
#include <functional>
#include <sstream>

#include "graph/json_io.h"

namespace editor {

namespace {

// A failed autosave is tried again this soon rather than after the whole interval.
constexpr double kRetrySeconds = 5.0;

// One fallback folder per user and config folder, so that two configurations never share one.
std::filesystem::path defaultFallbackDir(const std::filesystem::path& configDir) {
    std::error_code ec;
    std::filesystem::path tmp = std::filesystem::temp_directory_path(ec);
    if (ec) tmp = "/tmp";
    const size_t key = std::hash<std::string>{}(std::filesystem::absolute(configDir, ec).string());
    return tmp / ("shadegraph-recovery-" + std::to_string(::getuid()) + "-" + std::to_string(key % 1000000007u));
}

void removeFile(const std::filesystem::path& file) {
    std::error_code ec;
    std::filesystem::remove(file, ec);
    std::filesystem::remove(file.string() + ".path", ec);
}

std::optional<RecoveredGraph> read(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return std::nullopt;
    std::stringstream text;
    text << in.rdbuf();
    std::string original;
    std::ifstream pathFile(file.string() + ".path");
    std::getline(pathFile, original);
    const std::filesystem::path originalPath = original;
    graph::LoadResult loaded = graph::parseGraph(
        text.str(), file.string(), original.empty() ? std::filesystem::current_path() : originalPath.parent_path());
    if (!loaded.ok()) return std::nullopt;
    return RecoveredGraph{std::move(loaded.graph), originalPath};
}

std::filesystem::file_time_type writeTime(const std::filesystem::path& file) {
    std::error_code ec;
    const auto time = std::filesystem::last_write_time(file, ec);
    return ec ? std::filesystem::file_time_type::min() : time;
}

}  // namespace

Recovery::Recovery(std::filesystem::path configDir, double interval, std::filesystem::path fallbackDir)
    : m_file(configDir / "recovery.json"),
      m_fallback((fallbackDir.empty() ? defaultFallbackDir(configDir) : std::move(fallbackDir)) / "recovery.json"),
      m_interval(interval) {}

bool Recovery::write(const std::filesystem::path& file, const Document& document, std::string* error) const {
    // A plain graph file (the loader refuses unknown keys), its original path in a file beside it.
    std::error_code ec;
    std::filesystem::create_directories(file.parent_path(), ec);
    return graph::writeFileAtomically(file.string() + ".path", document.path().string(), error) &&
           graph::writeFileAtomically(file, graph::serializeGraph(document.graph()), error);
}

void Recovery::tick(const Document& document, double seconds) {
    if (!document.dirty()) {
        m_dirtyTime = 0.0;
        return;
    }
    m_dirtyTime += seconds;
    if (m_dirtyTime < m_interval || document.revision() == m_writtenRevision) return;
    m_dirtyTime = 0.0;
    std::string primaryError, fallbackError;
    if (write(m_file, document, &primaryError)) {
        removeFile(m_fallback);  // an older fallback must not shadow this one
    } else if (!write(m_fallback, document, &fallbackError)) {
        m_error = primaryError + "; and the fallback: " + fallbackError;
        m_dirtyTime = m_interval - kRetrySeconds;
        return;
    }
    m_error.clear();
    m_writtenRevision = document.revision();
}

void Recovery::discard() {
    removeFile(m_file);
    removeFile(m_fallback);
    m_writtenRevision = ~0ull;
    m_dirtyTime = 0.0;
    m_error.clear();
}

std::optional<RecoveredGraph> Recovery::pending() const {
    const bool fallbackNewer = writeTime(m_fallback) > writeTime(m_file);
    std::optional<RecoveredGraph> found = read(fallbackNewer ? m_fallback : m_file);
    return found ? found : read(fallbackNewer ? m_file : m_fallback);
}

}  // namespace editor
