#include "file_roles.hpp"

#include <filesystem>
#include <optional>
#include <system_error>

#include <cocotte/run/usage.hpp>

namespace cocotte::cli {
namespace {

namespace fs = std::filesystem;

// What decides sameness: the file itself when it exists, else the path made absolute and
// normal. Nothing for a device or pipe: writing one destroys no file.
struct FileIdentity {
    bool exists = false;
    fs::path path;
};

std::optional<FileIdentity> identity_of(const std::string& path) {
    if (path.empty()) return std::nullopt;
    std::error_code error;
    const fs::file_status status = fs::status(path, error);
    if (fs::exists(status) && !fs::is_regular_file(status)) return std::nullopt;
    FileIdentity identity;
    identity.exists = fs::exists(status);
    identity.path = fs::weakly_canonical(fs::absolute(path, error), error);
    if (error) identity.path = fs::absolute(path).lexically_normal();
    return identity;
}

bool same_file(const FileIdentity& a, const FileIdentity& b) {
    if (a.exists && b.exists) {
        std::error_code error;
        const bool equivalent = fs::equivalent(a.path, b.path, error);
        return !error && equivalent;
    }
    return a.path == b.path;
}

std::string named(const FileRole& role) {
    return role.option + " " + role.path;
}

}  // namespace

void refuse_overwriting(const std::vector<FileRole>& inputs, const std::vector<FileRole>& outputs) {
    for (std::size_t o = 0; o < outputs.size(); ++o) {
        const std::optional<FileIdentity> output = identity_of(outputs[o].path);
        if (!output) continue;
        for (const FileRole& input : inputs) {
            const std::optional<FileIdentity> read = identity_of(input.path);
            if (read && same_file(*output, *read)) {
                throw run::UsageError(named(outputs[o]) + " is the input " + named(input) +
                                      ": writing it would destroy the input; write to another "
                                      "file");
            }
        }
        for (std::size_t earlier = 0; earlier < o; ++earlier) {
            const std::optional<FileIdentity> other = identity_of(outputs[earlier].path);
            if (other && same_file(*output, *other)) {
                throw run::UsageError(named(outputs[o]) + " and " + named(outputs[earlier]) +
                                      " are the same file: one would overwrite the other");
            }
        }
    }
}

}  // namespace cocotte::cli
