// Recent files list as a JSON array of absolute paths.
#include "editor/recent_files.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "graph/json_io.h"

namespace editor {

RecentFiles::RecentFiles(std::filesystem::path configDir) : m_file(std::move(configDir) / "recent.json") {
    std::ifstream in(m_file);
    if (!in) return;
    const nlohmann::json list = nlohmann::json::parse(in, nullptr, false);
    if (!list.is_array()) return;
    for (const auto& item : list)
        if (item.is_string() && m_files.size() < kMax) m_files.push_back(item.get<std::string>());
}

void RecentFiles::add(const std::filesystem::path& path) {
    const std::string absolute = std::filesystem::absolute(path).lexically_normal().string();
    m_files.erase(std::remove(m_files.begin(), m_files.end(), absolute), m_files.end());
    m_files.insert(m_files.begin(), absolute);
    if (m_files.size() > kMax) m_files.resize(kMax);
    std::error_code ec;
    std::filesystem::create_directories(m_file.parent_path(), ec);
    graph::writeFileAtomically(m_file, nlohmann::json(m_files).dump(2) + "\n", nullptr);
}

}  // namespace editor
