// The editor's preferences, kept in <config>/preferences.json: for now the node library folders,
// searched after the command line's (--library) and before SHADEGRAPH_LIBRARY_PATH's.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace editor {

class Preferences {
public:
    // Reads <configDir>/preferences.json; a missing file is the defaults, and so is a broken one
    // (*problem says so when given, and the file is kept until the next change is written).
    explicit Preferences(std::filesystem::path configDir, std::string* problem = nullptr);

    const std::vector<std::string>& libraryFolders() const { return m_libraryFolders; }
    // Sets the folders (absolute, in search order; duplicates dropped) and writes the file
    // atomically; false with *error if it cannot be written (the new folders are kept for this run).
    bool setLibraryFolders(std::vector<std::string> folders, std::string* error);

private:
    std::filesystem::path m_file;
    std::vector<std::string> m_libraryFolders;
};

}  // namespace editor
