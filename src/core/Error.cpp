#include "core/Error.hpp"

#include <sstream>

namespace sph {

static std::string formatIOError(const std::string& file, int line, const std::string& key,
                                 const std::string& message) {
  std::ostringstream os;
  os << file;
  if (line > 0) os << ':' << line;
  os << ": ";
  if (!key.empty()) os << "key '" << key << "': ";
  os << message;
  return os.str();
}

FatalIOError::FatalIOError(const std::string& file, int line, const std::string& key,
                           const std::string& message)
    : FatalError(formatIOError(file, line, key, message)), file_(file), line_(line), key_(key) {}

std::string joinNames(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) {
    if (!s.empty()) s += ' ';
    s += n;
  }
  return s;
}

}  // namespace sph
