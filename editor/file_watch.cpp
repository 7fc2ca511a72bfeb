// File modification polling.
#include "editor/file_watch.h"

namespace editor {

bool FileWatch::changed(const std::filesystem::path& path, std::filesystem::file_time_type known, double seconds) {
    m_sinceCheck += seconds;
    if (path.empty() || m_sinceCheck < 1.0) return false;
    m_sinceCheck = 0.0;
    std::error_code ec;
    const std::filesystem::file_time_type time = std::filesystem::last_write_time(path, ec);
    if (ec || time == known || time == m_ignored) return false;
    m_ignored = time;  // report each change once
    return true;
}

}  // namespace editor
