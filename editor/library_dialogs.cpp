// Library folders in the Preferences window, and the "Save group to library" dialog.
#include "editor/library_dialogs.h"

#include <algorithm>

#include <imgui.h>

#include "editor/probe.h"

namespace editor {

namespace {

bool isFolder(const std::filesystem::path& path) {
    std::error_code ec;
    return std::filesystem::is_directory(path, ec);
}

// A folder of the search path, greyed out with a note when it does not exist.
void folderText(const std::string& folder) {
    if (isFolder(folder)) ImGui::TextUnformatted(folder.c_str());
    else ImGui::TextDisabled("%s  (not found)", folder.c_str());
}

std::filesystem::path startFolder(const std::vector<std::string>& folders) {
    return folders.empty() ? std::filesystem::current_path() : std::filesystem::path(folders.back()).parent_path();
}

}  // namespace

bool PreferencesWindow::draw(bool* open, Preferences& preferences, const LibrarySources& sources, const graph::Library& library,
                             std::string* error) {
    if (!*open) return false;
    bool changed = false;
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(620, 0), ImGuiCond_Appearing);
    if (ImGui::Begin("Preferences", open, ImGuiWindowFlags_NoSavedSettings)) {
        probe::record("preferences", ImGui::GetWindowPos(), ImVec2(ImGui::GetWindowPos().x + ImGui::GetWindowSize().x,
                                                                  ImGui::GetWindowPos().y + ImGui::GetWindowSize().y));
        ImGui::TextUnformatted("Node library folders");
        ImGui::TextDisabled("Searched in this order; their groups and node definitions join the palette.");
        ImGui::Separator();
        for (const std::string& folder : sources.commandLine) {
            folderText(folder);
            ImGui::SameLine();
            ImGui::TextDisabled("(--library)");
        }
        std::vector<std::string> folders = preferences.libraryFolders();
        std::optional<size_t> removed;
        for (size_t k = 0; k < folders.size(); ++k) {
            ImGui::PushID(static_cast<int>(k));
            if (ImGui::SmallButton("Remove")) removed = k;
            probe::recordItem("preferences/remove/" + std::to_string(k));
            ImGui::SameLine();
            folderText(folders[k]);
            ImGui::PopID();
        }
        for (const std::string& folder : sources.environment) {
            folderText(folder);
            ImGui::SameLine();
            ImGui::TextDisabled("(SHADEGRAPH_LIBRARY_PATH)");
        }
        if (sources.commandLine.empty() && folders.empty() && sources.environment.empty()) ImGui::TextDisabled("none yet");
        if (ImGui::Button("Add folder...")) m_folderDialog.openFolder("Add a node library folder", startFolder(folders));
        probe::recordItem("preferences/add_folder");
        if (std::optional<std::string> chosen = m_folderDialog.draw()) {
            folders.push_back(*chosen);
            changed = true;
        }
        if (removed) {
            folders.erase(folders.begin() + static_cast<std::ptrdiff_t>(*removed));
            changed = true;
        }
        if (changed && !preferences.setLibraryFolders(folders, error)) *error = "cannot save the preferences: " + *error;
        if (!library.problems.empty()) {
            ImGui::Separator();
            ImGui::TextUnformatted("Library problems");
            for (const graph::Diagnostic& d : library.problems)
                ImGui::TextColored(d.severity == graph::Severity::Error ? ImVec4(1.0f, 0.45f, 0.4f, 1.0f) : ImVec4(0.95f, 0.8f, 0.4f, 1.0f),
                                   "%s", d.format().c_str());
        }
    }
    ImGui::End();
    return changed;
}

std::optional<std::filesystem::path> SaveGroupDialog::draw(const graph::Library& library, Preferences& preferences,
                                                           bool* foldersChanged, std::string* error) {
    const char* id = "Save group to library###save_group";
    if (m_requested) {
        ImGui::OpenPopup(id);
        m_requested = false;
    }
    if (!ImGui::BeginPopupModal(id, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return std::nullopt;
    std::optional<std::filesystem::path> chosen;
    std::vector<std::string> folders;
    for (const std::filesystem::path& folder : library.searchPath)
        if (isFolder(folder)) folders.push_back(std::filesystem::absolute(folder).lexically_normal().string());
    auto chosenAt = std::find(folders.begin(), folders.end(), m_folder);
    if (chosenAt == folders.end() && !folders.empty()) m_folder = *(chosenAt = folders.begin());
    ImGui::Text("Group \"%s\" and the groups it uses, as one file of a node library:", m_group.c_str());
    if (folders.empty()) {
        ImGui::TextDisabled("No library folder yet: add one (it is kept in the preferences).");
    } else {
        ImGui::SetNextItemWidth(480);
        if (ImGui::BeginCombo("##folder", m_folder.c_str())) {
            for (const std::string& folder : folders)
                if (ImGui::Selectable(folder.c_str(), folder == m_folder)) m_folder = folder;
            ImGui::EndCombo();
        }
        ImGui::TextDisabled("writes %s", (std::filesystem::path(m_folder) / (m_group + ".json")).string().c_str());
    }
    if (ImGui::Button("Add a library folder...")) m_folderDialog.openFolder("Add a node library folder", startFolder(preferences.libraryFolders()));
    probe::recordItem("save_group/add_folder");
    if (std::optional<std::string> added = m_folderDialog.draw()) {
        std::vector<std::string> all = preferences.libraryFolders();
        all.push_back(*added);
        if (!preferences.setLibraryFolders(all, error)) *error = "cannot save the preferences: " + *error;
        *foldersChanged = true;
        m_folder = preferences.libraryFolders().empty() ? *added : preferences.libraryFolders().back();  // chosen once the library has it
    }
    ImGui::Separator();
    ImGui::BeginDisabled(folders.empty());
    if (ImGui::Button("Save")) {
        chosen = m_folder;
        ImGui::CloseCurrentPopup();
    }
    probe::recordItem("save_group/save");
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return chosen;
}

}  // namespace editor
