// The files a command reads and writes, checked before any work: an output that is one of the
// inputs would destroy it, and two outputs that are one file would leave only the last.
#pragma once

#include <string>
#include <vector>

namespace cocotte::cli {

// One file of the command line: the option that names it and the path given.
struct FileRole {
    std::string option;
    std::string path;
};

// Throws run::UsageError naming both options when an output is the same file as an input or as
// another output (the same path however spelt, a hard link, or a symlink to it). Empty paths
// (options not given) and devices or pipes (/dev/null, /dev/stdout) are left out.
void refuse_overwriting(const std::vector<FileRole>& inputs, const std::vector<FileRole>& outputs);

}  // namespace cocotte::cli
