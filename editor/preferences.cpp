// Preferences as a JSON object: {"library_folders": ["/abs/path", ...]}.
#include "editor/preferences.h"

#include <algorithm>
#include <fstream>

#include <nlohmann/json.hpp>

#include "graph/atomic_file.h"

namespace editor {

Preferences::Preferences(std::filesystem::path configDir, std::string* problem) : m_file(std::move(configDir) / "preferences.json") {
    std::ifstream in(m_file);
    if (!in) return;
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    const nlohmann::json* folders = j.is_object() && j.contains("library_folders") ? &j["library_folders"] : nullptr;
    if (!j.is_object() || (folders && !folders->is_array())) {
        if (problem) *problem = m_file.string() + " is not a preferences file (a JSON object); the defaults are used";
        return;
    }
    if (!folders) return;
    for (const auto& item : *folders)
        if (item.is_string() && !item.get<std::string>().empty()) m_libraryFolders.push_back(item.get<std::string>());
}

bool Preferences::setLibraryFolders(std::vector<std::string> folders, std::string* error) {
    m_libraryFolders.clear();
    for (std::string& folder : folders) {
        if (folder.empty()) continue;
        std::string absolute = std::filesystem::absolute(folder).lexically_normal().string();
        if (absolute.size() > 1 && absolute.back() == '/') absolute.pop_back();  // "lib/" and "lib" are one folder
        if (std::find(m_libraryFolders.begin(), m_libraryFolders.end(), absolute) == m_libraryFolders.end())
            m_libraryFolders.push_back(std::move(absolute));
    }
    std::error_code ec;
    std::filesystem::create_directories(m_file.parent_path(), ec);
    const nlohmann::json j = {{"library_folders", m_libraryFolders}};
    return graph::writeFileAtomically(m_file, j.dump(2) + "\n", error);
}

}  // namespace editor
