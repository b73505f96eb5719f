#pragma once
// Errors in the OpenFOAM manner: where (file, line, key), what was expected, the valid choices.
#include <stdexcept>
#include <string>
#include <vector>

namespace sph {

class FatalError : public std::runtime_error {
 public:
  explicit FatalError(const std::string& message) : std::runtime_error(message) {}
};

// An error in an input file: names the file, the line and the key.
class FatalIOError : public FatalError {
 public:
  FatalIOError(const std::string& file, int line, const std::string& key, const std::string& message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
};

// "a b c" from a list of names, for messages such as "valid: a b c".
std::string joinNames(const std::vector<std::string>& names);

}  // namespace sph
