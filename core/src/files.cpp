// The only file access in core/: whole files read in one buffer, files written atomically.
#include <cocotte/io.hpp>

#include <cstdint>
#include <fstream>
#include <system_error>

#ifdef _WIN32
#include <process.h>
#else
#include <unistd.h>
#endif

namespace cocotte {
namespace {

namespace fs = std::filesystem;

// Files are read in one buffer; beyond this size that buffer is not worth the risk.
constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t{2} << 30;

bool write_whole_file(const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) return false;
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out) return false;
    out.close();
    return !out.fail();
}

long process_id() {
#ifdef _WIN32
    return static_cast<long>(_getpid());
#else
    return static_cast<long>(getpid());
#endif
}

}  // namespace

std::string read_text_file(const std::filesystem::path& path) {
    const std::string file = path.string();
    std::error_code error;
    const std::uintmax_t size = fs::file_size(path, error);
    if (error) throw InputError(file, 0, "", "cannot open file: " + error.message());
    if (size > kMaxFileBytes) {
        throw InputError(
            file, 0, "",
            "the file has " + std::to_string(size) + " bytes; files larger than 2 GiB are refused");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(file, 0, "", "cannot open file");
    std::string buffer(size, '\0');
    in.read(buffer.data(), static_cast<std::streamsize>(size));
    if (in.gcount() != static_cast<std::streamsize>(size)) {
        throw InputError(file, 0, "",
                         "cannot read the file: got " + std::to_string(in.gcount()) + " of " +
                             std::to_string(size) + " bytes");
    }
    return buffer;
}

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
    std::error_code error;
    const fs::file_status status = fs::status(path, error);  // of what a symlink points to
    if (fs::is_directory(status)) {
        throw std::runtime_error("cannot write " + path.string() + ": it is a directory");
    }
    if (fs::exists(status) && !fs::is_regular_file(status)) {
        // A device or a pipe (/dev/null, /dev/stdout, a shell's >(...)): renaming a temporary
        // file over it would replace the device itself, so it is written in place.
        if (!write_whole_file(path, text)) {
            throw std::runtime_error("cannot write " + path.string());
        }
        return;
    }
    // The temporary goes beside the file a symlink names, and the rename replaces that file:
    // renaming over the symlink would turn it into a copy and leave its target stale.
    const fs::path target = fs::is_symlink(fs::symlink_status(path, error)) && fs::exists(status)
                                ? fs::canonical(path)
                                : path;
    fs::path temporary = target;
    temporary += ".tmp-" + std::to_string(process_id());
    std::error_code ignored;
    if (!write_whole_file(temporary, text)) {
        fs::remove(temporary, ignored);
        throw std::runtime_error("cannot write " + path.string() + ": writing the temporary file " +
                                 temporary.string() + " failed");
    }
    fs::rename(temporary, target, error);
    if (error) {
        fs::remove(temporary, ignored);
        throw std::runtime_error("cannot write " + path.string() + ": " + error.message());
    }
}

}  // namespace cocotte
