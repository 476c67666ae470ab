// A scratch folder per test (made fresh, removed afterwards) and whole-file reads and writes.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace cocotte::test_support {

// A new folder under the system's temporary folder, unique even when tests of several
// processes run at once; removed with everything in it when the object goes.
class ScratchDir {
  public:
    // Named after the running GoogleTest test.
    ScratchDir();
    // `name` says what the folder is for, in its path.
    explicit ScratchDir(const std::string& name);
    ~ScratchDir();
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;

    const std::filesystem::path& path() const { return path_; }
    std::string operator/(const std::string& name) const { return (path_ / name).string(); }
    // Writes `text` into the file `name` (its folders made as needed) and returns its path.
    std::filesystem::path write(const std::string& name, const std::string& text) const;

  private:
    std::filesystem::path path_;
};

// The file's bytes; empty when it cannot be read.
std::string read_text(const std::filesystem::path& path);
void write_text(const std::filesystem::path& path, const std::string& text);

// The entries of `folder`, sorted by name (frames in frame order).
std::vector<std::filesystem::path> files_in(const std::filesystem::path& folder);

}  // namespace cocotte::test_support
