// Listing folders for the import panel: errors become messages, the listing stays.
#include "file_browser.hpp"

#include <algorithm>
#include <system_error>

namespace cocotte::studio {

namespace fs = std::filesystem;

FileBrowser::FileBrowser(fs::path folder) {
    std::error_code error;
    fs::path absolute = fs::absolute(folder, error);
    folder_ = error ? folder : absolute.lexically_normal();
    open(folder_);
}

void FileBrowser::open(const fs::path& folder) {
    std::error_code error;
    fs::path target = fs::absolute(folder, error).lexically_normal();
    if (error) target = folder;
    // A trailing separator (from lexically_normal of "a/b/..") would make parent_path() a no-op.
    if (target.has_relative_path() && target.filename().empty()) target = target.parent_path();
    std::vector<Entry> entries;
    fs::directory_iterator it(target, fs::directory_options::skip_permission_denied, error);
    for (; !error && it != fs::directory_iterator(); it.increment(error)) {
        std::error_code kind_error;
        entries.push_back({it->path().filename().string(), it->is_directory(kind_error)});
    }
    if (error) {
        error_ = "Cannot list " + target.string() + ": " + error.message();
        return;
    }
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
        return a.folder != b.folder ? a.folder : a.name < b.name;
    });
    folder_ = target;
    entries_ = std::move(entries);
    error_.clear();
}

}  // namespace cocotte::studio
