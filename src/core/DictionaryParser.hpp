#pragma once
// Builds a Dictionary from tokens: entries, sub-dictionaries, #include, macro expansion with
// OpenFOAM's scoping, and the syntax errors (missing ';', unbalanced brackets, ...).
#include <filesystem>
#include <string>
#include <vector>

#include "core/Dictionary.hpp"

namespace sph {

class DictionaryParser {
 public:
  DictionaryParser(const std::vector<Token>& tokens, std::filesystem::path dir, int includeDepth = 0);

  // Parses entries up to the end of the tokens into d.
  void parseAll(Dictionary& d);
  // Parses the dictionary whose '{' is tokens[pos] into d; returns the index past its '}'.
  std::size_t parseBraced(Dictionary& d, std::size_t pos);

  static void parseFile(Dictionary& d, const std::filesystem::path& file, int includeDepth);

  // Macro name without '$': "a", "a.b", ":a.b", "..a", ".a"; nullptr when not found.
  static const Entry* findMacro(const Dictionary& scope, const std::string& name);
  // Adds e to d; a dictionary merges into an existing one, a value replaces the old one in place.
  static void addEntry(Dictionary& d, Entry e);
  static void rename(Dictionary& d, const std::string& name);
  static void clearParents(Dictionary& d);
  static std::vector<Token> contentTokens(const Dictionary& d);
  static void markUsed(const Entry& e, bool used = true);  // recursively

 private:
  void body(Dictionary& d, const Token* open);
  void directive(Dictionary& d, const Token& t);
  void mergeMacro(Dictionary& d, const Token& t);
  std::vector<Token> readValue(const Token& key);
  std::vector<Token> expand(const Dictionary& d, const std::string& key, const std::vector<Token>& v,
                            std::shared_ptr<Dictionary>& asDict) const;

  static const Entry* local(const Dictionary& d, const std::string& key);
  static const Entry* dotted(const Dictionary& d, const std::string& key, bool outward);

  bool atEnd() const { return pos_ >= tokens_.size(); }
  const std::vector<Token>& tokens_;
  std::size_t pos_ = 0;
  std::filesystem::path dir_;
  int includeDepth_;
};

}  // namespace sph
