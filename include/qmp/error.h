/// @file
/// @brief The one exception type for bad user input.
///
/// Every layer throws InputError for input that a user can fix (a missing
/// file, an unknown key, a start in collision). Its message is one line that
/// names the file and the field. The CLI turns it into exit code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace qmp {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace qmp
