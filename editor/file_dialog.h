// A small file browser in ImGui (Debian 12 packages no native file dialog library): folders to
// walk, files filtered by extension, a name field for saving, and a path field that takes a typed
// folder or file.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace editor {

class FileDialog {
public:
    // Opens the dialog at `folder`; `save` adds a file name field (prefilled with `name`).
    void open(const std::string& title, const std::filesystem::path& folder, std::vector<std::string> extensions,
              bool save, const std::string& name = "");
    // Opens it to choose a folder (a node library's): folders only, and "Use this folder".
    void openFolder(const std::string& title, const std::filesystem::path& folder);
    // Draws it while open; returns the chosen absolute path once, when the user confirms.
    std::optional<std::string> draw();

private:
    void list();

    bool m_requested = false;
    std::string m_title;
    std::filesystem::path m_folder;
    std::vector<std::string> m_extensions;
    bool m_save = false;
    bool m_folderOnly = false;
    std::string m_name;
    std::string m_problem;  // what the typed path was not
    std::vector<std::filesystem::path> m_folders, m_files;
};

}  // namespace editor
