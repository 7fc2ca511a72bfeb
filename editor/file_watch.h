// Notices when the document's file is changed on disk by another program (polling its
// last-write time about once a second; cheap and portable).
#pragma once

#include <filesystem>

namespace editor {

class FileWatch {
public:
    // True once when `path`'s write time differs from `known` (the time of our own open or save).
    bool changed(const std::filesystem::path& path, std::filesystem::file_time_type known, double seconds);
    // Stops reporting the current change (the user chose to keep their version).
    void ignore(std::filesystem::file_time_type time) { m_ignored = time; }

private:
    double m_sinceCheck = 0.0;
    std::filesystem::file_time_type m_ignored{};
};

}  // namespace editor
