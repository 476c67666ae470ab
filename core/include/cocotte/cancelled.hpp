// What learn() throws when its observer asked it to stop, from between two steps or from
// within one step's fits.
#pragma once

#include <stdexcept>

namespace cocotte {

class LearnCancelled : public std::runtime_error {
  public:
    LearnCancelled() : std::runtime_error("learning was cancelled") {}
};

}  // namespace cocotte
