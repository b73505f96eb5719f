#include "io/CaseDirectory.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>

#include "core/Error.hpp"

namespace sph {

namespace {

namespace fs = std::filesystem;

// The whole of s as a finite number, or nothing.
std::optional<double> parseNumber(const std::string& s) {
  if (s.empty()) return std::nullopt;
  double v = 0;
  const char* first = s.data();
  if (*first == '+') ++first;
  auto [ptr, ec] = std::from_chars(first, s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\n\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\n\r");
  return s.substr(b, e - b + 1);
}

// Tolerance for matching a time typed by the user against a folder's value.
bool sameTime(double a, double b) {
  return std::abs(a - b) <= 1e-12 + 1e-8 * std::max(std::abs(a), std::abs(b));
}

struct TimeRange {
  bool exact = false;
  double lo = -HUGE_VAL, hi = HUGE_VAL;
  bool contains(double t) const {
    if (exact) return sameTime(t, lo);
    return (t >= lo || sameTime(t, lo)) && (t <= hi || sameTime(t, hi));
  }
};

std::vector<TimeRange> parseRanges(const std::string& ranges) {
  std::vector<TimeRange> out;
  std::string items = ranges;
  std::replace(items.begin(), items.end(), ',', ' ');
  std::size_t pos = 0;
  const auto bad = [&](const std::string& item, const std::string& why) {
    return FatalError("-time '" + ranges + "': invalid item '" + item + "' (" + why +
                      "); expected a value (0.5) or a range (0:1, :0.2, 1:), separated by commas");
  };
  while (pos < items.size()) {
    const auto b = items.find_first_not_of(" \t\n\r", pos);
    if (b == std::string::npos) break;
    auto e = items.find_first_of(" \t\n\r", b);
    if (e == std::string::npos) e = items.size();
    const std::string item = items.substr(b, e - b);
    pos = e;
    TimeRange r;
    const auto colon = item.find(':');
    if (colon == std::string::npos) {
      const auto v = parseNumber(item);
      if (!v) throw bad(item, "not a number");
      r.exact = true;
      r.lo = r.hi = *v;
    } else {
      if (item.find(':', colon + 1) != std::string::npos) throw bad(item, "more than one ':'");
      const std::string a = trim(item.substr(0, colon)), c = trim(item.substr(colon + 1));
      if (!a.empty()) {
        const auto v = parseNumber(a);
        if (!v) throw bad(item, "'" + a + "' is not a number");
        r.lo = *v;
      }
      if (!c.empty()) {
        const auto v = parseNumber(c);
        if (!v) throw bad(item, "'" + c + "' is not a number");
        r.hi = *v;
      }
      if (r.lo > r.hi) throw bad(item, "the start is after the end");
    }
    out.push_back(r);
  }
  if (out.empty()) throw FatalError("-time '" + ranges + "': no time or range given");
  return out;
}

}  // namespace

CaseDirectory::CaseDirectory(fs::path root) : root_(std::move(root)) {}

std::string CaseDirectory::caseName() const {
  fs::path p = fs::absolute(root_).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

std::vector<TimeEntry> CaseDirectory::times() const {
  std::vector<TimeEntry> out;
  std::error_code ec;
  for (fs::directory_iterator it(root_, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.empty() || name.front() == '.') continue;
    const auto v = parseNumber(name);
    if (!v) continue;
    std::error_code ec2;
    if (!it->is_directory(ec2) || !fs::is_regular_file(it->path() / "particles.h5", ec2)) continue;
    out.push_back({*v, name});
  }
  std::sort(out.begin(), out.end(), [](const TimeEntry& a, const TimeEntry& b) {
    return a.value != b.value ? a.value < b.value : a.name < b.name;
  });
  return out;
}

std::vector<TimeEntry> CaseDirectory::selectTimes(const std::string& ranges) const {
  const std::vector<TimeRange> rs = parseRanges(ranges);
  std::vector<TimeEntry> out;
  for (const TimeEntry& t : times())
    if (std::any_of(rs.begin(), rs.end(), [&](const TimeRange& r) { return r.contains(t.value); }))
      out.push_back(t);
  return out;
}

std::vector<TimeEntry> CaseDirectory::latestTime() const {
  std::vector<TimeEntry> all = times();
  if (all.empty()) return {};
  return {all.back()};
}

std::vector<fs::path> CaseDirectory::processorDirs() const {
  std::vector<std::pair<unsigned long, fs::path>> found;
  std::error_code ec;
  const std::string prefix = "processor";
  for (fs::directory_iterator it(root_, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string digits = name.substr(prefix.size());
    if (!std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) continue;
    std::error_code ec2;
    if (!it->is_directory(ec2)) continue;
    unsigned long n = 0;
    auto [ptr, perr] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
    if (perr != std::errc()) continue;
    found.emplace_back(n, it->path());
  }
  std::sort(found.begin(), found.end());
  std::vector<fs::path> out;
  for (auto& [n, p] : found) out.push_back(p);
  return out;
}

}  // namespace sph
