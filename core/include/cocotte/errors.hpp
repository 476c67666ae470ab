// The error every reader of user files throws: CSV, structure, model and trace files alike.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace cocotte {

// Bad input: the message names the file, the line (1-based) and the field when known.
class InputError : public std::runtime_error {
  public:
    InputError(std::string file, std::size_t line, std::string field, const std::string& what);
    const std::string& file() const { return file_; }
    std::size_t line() const { return line_; }  // 0 when the error is not about one line
    const std::string& field() const { return field_; }

  private:
    std::string file_;
    std::size_t line_;
    std::string field_;
};

}  // namespace cocotte
