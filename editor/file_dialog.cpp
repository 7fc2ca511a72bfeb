// File browser popup.
#include "editor/file_dialog.h"

#include <algorithm>
#include <cstdio>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "editor/probe.h"
#include "graph/preview.h"

namespace editor {

void FileDialog::open(const std::string& title, const std::filesystem::path& folder, std::vector<std::string> extensions,
                      bool save, const std::string& name) {
    m_requested = true;
    m_title = title;
    m_folder = std::filesystem::absolute(folder).lexically_normal();
    m_extensions = std::move(extensions);
    m_save = save;
    m_folderOnly = false;
    m_name = name;
    m_problem.clear();
    list();
}

void FileDialog::openFolder(const std::string& title, const std::filesystem::path& folder) {
    open(title, folder, {}, false);
    m_folderOnly = true;
    list();
}

void FileDialog::list() {
    m_folders.clear();
    m_files.clear();
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(m_folder, ec)) {
        if (entry.path().filename().string().rfind('.', 0) == 0) continue;  // hidden
        if (entry.is_directory(ec)) m_folders.push_back(entry.path());
        else if (m_folderOnly) continue;
        else if (m_extensions.empty() || std::count(m_extensions.begin(), m_extensions.end(), graph::lowerExtension(entry.path().string())))
            m_files.push_back(entry.path());
    }
    std::sort(m_folders.begin(), m_folders.end());
    std::sort(m_files.begin(), m_files.end());
}

std::optional<std::string> FileDialog::draw() {
    // The ID after ### is what ImGui keys the popup by: this dialog's own, so that two dialogs
    // drawn in one window (the preview's mesh and environment files) never share a popup.
    char key[48];
    std::snprintf(key, sizeof key, "###file_dialog_%p", static_cast<const void*>(this));
    const std::string id = m_title + key;
    if (m_requested) {
        ImGui::OpenPopup(id.c_str());
        m_requested = false;
    }
    ImGui::SetNextWindowSize(ImVec2(560, 420), ImGuiCond_Appearing);
    if (!ImGui::BeginPopupModal(id.c_str())) return std::nullopt;

    std::optional<std::string> chosen;
    std::string folder = m_folder.string();
    ImGui::SetNextItemWidth(-1);
    // Focused when the dialog opens, all selected: a typed or pasted path replaces it.
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    if (ImGui::InputText("##folder", &folder, ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll)) {
        // A folder is entered; a file (or, when saving, a new name in a folder that exists) is the choice.
        std::filesystem::path typed(folder);
        if (typed.is_relative()) typed = m_folder / typed;
        typed = typed.lexically_normal();
        std::error_code ec;
        m_problem.clear();
        if (std::filesystem::is_directory(typed, ec)) {
            m_folder = typed;
            list();
            if (m_folderOnly) chosen = typed.string();  // Enter on a typed folder takes it
        } else if (m_folderOnly) {
            m_problem = "no such folder: " + typed.string();
        } else if (std::filesystem::is_regular_file(typed, ec) ||
                   (m_save && !typed.filename().empty() && std::filesystem::is_directory(typed.parent_path(), ec))) {
            chosen = typed.string();
        } else {
            m_problem = "no such file or folder: " + typed.string();
        }
    }
    if (!m_problem.empty()) ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.4f, 1.0f), "%s", m_problem.c_str());
    ImGui::BeginChild("entries", ImVec2(0, -ImGui::GetFrameHeightWithSpacing() * (m_save ? 2.2f : 1.2f)), true);
    std::optional<std::filesystem::path> enter;
    if (ImGui::Selectable("../")) enter = m_folder.parent_path();
    for (const auto& f : m_folders)
        if (ImGui::Selectable((f.filename().string() + "/").c_str())) enter = f;
    for (const auto& f : m_files) {
        if (ImGui::Selectable(f.filename().string().c_str(), f.filename() == m_name, ImGuiSelectableFlags_AllowDoubleClick)) {
            m_name = f.filename().string();
            if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left) || !m_save) chosen = f.string();
        }
    }
    ImGui::EndChild();
    if (enter) {
        m_folder = *enter;
        list();
    }
    if (m_save) {
        ImGui::SetNextItemWidth(-1);
        if (ImGui::InputTextWithHint("##name", "file name", &m_name, ImGuiInputTextFlags_EnterReturnsTrue) && !m_name.empty())
            chosen = (m_folder / m_name).string();
    }
    if (m_folderOnly) {
        if (ImGui::Button("Use this folder")) chosen = m_folder.string();
        probe::recordItem("file_dialog/use_folder");
    } else if (ImGui::Button(m_save ? "Save" : "Open") && !m_name.empty()) {
        chosen = (m_folder / m_name).string();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) ImGui::CloseCurrentPopup();
    if (chosen) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return chosen;
}

}  // namespace editor
