#pragma once
/// \file
/// \brief The two kinds of failure: bad input (exit 2) and everything else (exit 1).
#include <stdexcept>
#include <string>

namespace pilepick {

/// \brief Bad input from a user's file or argument. Its message is one line,
/// "FILE: FIELD: PROBLEM", so a person can find and fix the offending value.
class InputError : public std::runtime_error {
public:
  /// \brief `field` may be empty when the problem concerns the whole file.
  InputError(const std::string& file, const std::string& field, const std::string& problem)
      : std::runtime_error(compose(file, field, problem)) {}

private:
  static std::string compose(const std::string& file, const std::string& field,
                             const std::string& problem) {
    std::string s = file;
    if (!field.empty()) s += ": " + field;
    return s + ": " + problem;
  }
};

}  // namespace pilepick
