// The node libraries in the editor: the Preferences window's library folders, and "Save group to
// library" (graph/library.h). The app owns the library; it saves and reloads when these say so.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "editor/file_dialog.h"
#include "editor/preferences.h"
#include "graph/library.h"

namespace editor {

// Where library folders come from, in search order (graph::librarySearchPath).
struct LibrarySources {
    std::vector<std::string> commandLine;  // --library
    std::vector<std::string> environment;  // SHADEGRAPH_LIBRARY_PATH's
};

class PreferencesWindow {
public:
    // Draws the window while *open: the library folders in search order (the preferences' own with
    // Remove, and an "Add folder..."), and the problems of the library files. True when the
    // preferences' folders changed (written already; *error if that failed).
    bool draw(bool* open, Preferences& preferences, const LibrarySources& sources, const graph::Library& library,
              std::string* error);

private:
    FileDialog m_folderDialog;
};

class SaveGroupDialog {
public:
    void open(const std::string& group) {
        m_group = group;
        m_requested = true;
    }
    // Draws the dialog while open: the folder to save the group in (one of the library search
    // path's that exist, or one added to the preferences here). Returns the folder once,
    // when the user saves; *foldersChanged when a folder was added to the preferences.
    std::optional<std::filesystem::path> draw(const graph::Library& library, Preferences& preferences,
                                              bool* foldersChanged, std::string* error);
    const std::string& group() const { return m_group; }

private:
    std::string m_group;
    bool m_requested = false;
    std::string m_folder;  // the folder chosen (absolute)
    FileDialog m_folderDialog;
};

}  // namespace editor
