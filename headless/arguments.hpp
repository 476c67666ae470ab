// Numeric command-line values checked by range: the options schema's own checks, so every
// command refuses "-1" or an overflowing count with the same message.
#pragma once

#include <cocotte/run/options.hpp>

namespace cocotte::cli {

using run::parse_integer;
using run::parse_row_count;

}  // namespace cocotte::cli
