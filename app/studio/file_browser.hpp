// The import panel's small file browser: a folder's entries, listed with std::filesystem,
// without ever throwing at the UI (an unreadable folder is a message).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace cocotte::studio {

// A folder's entries for the import panel: folders first, then files, each by name.
class FileBrowser {
  public:
    struct Entry {
        std::string name;
        bool folder = false;
    };
    // Starts in `folder` (made absolute); an unreadable one is reported, not thrown.
    explicit FileBrowser(std::filesystem::path folder);
    const std::filesystem::path& folder() const { return folder_; }
    const std::vector<Entry>& entries() const { return entries_; }
    // Why the folder could not be listed (permission, gone); empty when it was.
    const std::string& error() const { return error_; }
    // Into a subfolder (an entry's name) or a given folder; on failure the listing and the
    // folder stay as they were and error() says why.
    void open(const std::filesystem::path& folder);
    void enter(const std::string& name) { open(folder_ / name); }
    void up() { open(folder_.parent_path()); }
    // Lists the folder again (files appear and go).
    void refresh() { open(folder_); }

  private:
    std::filesystem::path folder_;
    std::vector<Entry> entries_;
    std::string error_;
};

}  // namespace cocotte::studio
