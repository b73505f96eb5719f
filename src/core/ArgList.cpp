#include "core/ArgList.hpp"

#include <iomanip>
#include <iostream>

#include "core/Error.hpp"

namespace sph {

ArgList::ArgList(std::string program, std::string synopsis)
    : program_(std::move(program)), synopsis_(std::move(synopsis)) {
  addOption("case", "DIR", "case directory (default: the current folder)");
  addBoolOption("help", "print this usage and exit");
}

void ArgList::addOption(const std::string& name, const std::string& argName, const std::string& help) {
  options_[name] = {argName, help};
}
void ArgList::addBoolOption(const std::string& name, const std::string& help) { options_[name] = {"", help}; }
void ArgList::addTimeOptions() {
  addOption("time", "RANGES", "times to process, e.g. '0.5', '0:1', ':0.2,1.5', '1:' (comma-separated)");
  addBoolOption("latestTime", "process the latest time only");
}
void ArgList::addParallelOption() {
  addBoolOption("parallel", "run in parallel (under mpirun) on processorN/");
}
void ArgList::addDryRunOption() { addBoolOption("dry-run", "report what would be done, write nothing"); }
void ArgList::addNoFunctionObjectsOption() {
  addBoolOption("noFunctionObjects", "do not run the function objects of controlDict");
}

bool ArgList::parse(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a.size() > 1 && a[0] == '-' && !(a[1] >= '0' && a[1] <= '9')) {
      std::string name = a.substr(a[1] == '-' ? 2 : 1);
      auto it = options_.find(name);
      if (it == options_.end()) {
        std::vector<std::string> names;
        for (const auto& [n, o] : options_) names.push_back("-" + n);
        throw FatalError(program_ + ": unknown option '" + a + "'; valid: " + joinNames(names) + "\n(see " +
                         program_ + " -help)");
      }
      if (name == "help") {
        printUsage(std::cout);
        return false;
      }
      if (it->second.argName.empty()) {
        values_[name] = "";
      } else {
        if (i + 1 >= argc) throw FatalError(program_ + ": option '" + a + "' expects " + it->second.argName);
        values_[name] = argv[++i];
        repeated_[name].push_back(values_[name]);
      }
    } else {
      positional_.push_back(a);
    }
  }
  if (found("case")) case_ = values_["case"];
  if (!std::filesystem::is_directory(case_))
    throw FatalError(program_ + ": case directory '" + case_.string() + "' does not exist");
  return true;
}

const std::string& ArgList::get(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw FatalError(program_ + ": option -" + name + " is required");
  return it->second;
}

std::vector<std::string> ArgList::values(const std::string& name) const {
  auto it = repeated_.find(name);
  return it == repeated_.end() ? std::vector<std::string>{} : it->second;
}

std::string ArgList::getOr(const std::string& name, const std::string& def) const {
  auto it = values_.find(name);
  return it == values_.end() ? def : it->second;
}

void ArgList::printUsage(std::ostream& os) const {
  os << "Usage: " << program_ << " [OPTIONS]\n\n" << synopsis_ << "\n\nOptions:\n";
  for (const auto& [name, o] : options_) {
    std::string flag = "-" + name + (o.argName.empty() ? "" : " " + o.argName);
    os << "  " << std::left << std::setw(24) << flag << o.help << '\n';
  }
}

int runProgram(const std::function<int()>& body) {
  try {
    return body();
  } catch (const FatalError& e) {
    std::cerr << "\n--> FATAL ERROR\n" << e.what() << "\n" << std::endl;
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "\n--> FATAL ERROR (unexpected)\n" << e.what() << "\n" << std::endl;
    return 1;
  }
}

}  // namespace sph
