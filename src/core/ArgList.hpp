#pragma once
// Command-line arguments with OpenFOAM's common flags (DESIGN §1): -case DIR, -help,
// -time RANGES, -latestTime, -parallel, -noFunctionObjects, -dry-run, per program.
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace sph {

class ArgList {
 public:
  ArgList(std::string program, std::string synopsis);

  void addOption(const std::string& name, const std::string& argName, const std::string& help);
  void addBoolOption(const std::string& name, const std::string& help);
  void addTimeOptions();     // -time RANGES, -latestTime
  void addParallelOption();  // -parallel
  void addDryRunOption();    // -dry-run
  void addNoFunctionObjectsOption();

  // Returns false when -help was given (usage printed); throws FatalError on a bad flag.
  bool parse(int argc, char** argv);

  bool found(const std::string& name) const { return values_.count(name) != 0; }
  const std::string& get(const std::string& name) const;
  // Every value given to an option that may be repeated (-func a -func b), in order.
  std::vector<std::string> values(const std::string& name) const;
  std::string getOr(const std::string& name, const std::string& def) const;
  const std::filesystem::path& caseDir() const { return case_; }
  const std::string& program() const { return program_; }
  const std::vector<std::string>& positional() const { return positional_; }
  void printUsage(std::ostream& os) const;

 private:
  struct Option {
    std::string argName, help;
  };
  std::string program_, synopsis_;
  std::map<std::string, Option> options_;
  std::map<std::string, std::string> values_;
  std::map<std::string, std::vector<std::string>> repeated_;
  std::vector<std::string> positional_;
  std::filesystem::path case_ = ".";
};

// Runs a program body, turning a FatalError into a clear message on stderr and exit code 1.
int runProgram(const std::function<int()>& body);

}  // namespace sph
