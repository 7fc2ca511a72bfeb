// The recently opened files, most recent first, kept in <config>/recent.json.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace editor {

class RecentFiles {
public:
    static constexpr size_t kMax = 10;
    // Reads <configDir>/recent.json (a missing or broken file is an empty list).
    explicit RecentFiles(std::filesystem::path configDir);
    // Moves `path` to the front and writes the list back.
    void add(const std::filesystem::path& path);
    const std::vector<std::string>& files() const { return m_files; }

private:
    std::filesystem::path m_file;
    std::vector<std::string> m_files;
};

}  // namespace editor
