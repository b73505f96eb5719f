#pragma once
// Reader for OpenFOAM-syntax dictionaries (DESIGN §2): FoamFile header, `key value;`, nested
// dictionaries, lists (of scalars, words, vectors, dictionaries), comments, #include, and
// macros with OpenFOAM's scoping ($name, $a.b, $:a.b, $..a, `$d;` merging dictionary d).
// Look-ups are typed; errors name the file, the line, the key and what was expected.
// Keys that nobody looked up are reported by warnUnused() so a misspelt key is not silent.
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/Error.hpp"
#include "core/Types.hpp"

namespace sph {

// One token of an entry's value as read from the file.
struct Token {
  enum class Kind { word, number, string, punct };  // punct: ( ) [ ] { } ;
  Kind kind = Kind::word;
  std::string text;   // the token as written (strings without their quotes)
  double number = 0;  // for Kind::number
  std::string file;
  int line = 0;
};

class Dictionary;

// An entry is either a sub-dictionary or a stream of value tokens (after macro expansion).
struct Entry {
  std::string keyword;
  std::string file;
  int line = 0;
  std::shared_ptr<Dictionary> dict;  // non-null for a sub-dictionary
  std::vector<Token> tokens;         // the value otherwise (without the closing ';')
  mutable bool used = false;
};

class Dictionary {
 public:
  Dictionary() = default;
  Dictionary(const Dictionary&);
  Dictionary& operator=(const Dictionary&);
  Dictionary(Dictionary&&) noexcept = default;
  Dictionary& operator=(Dictionary&&) noexcept = default;

  // Reads and parses a file; throws FatalIOError naming file and line on any syntax error.
  static Dictionary read(const std::filesystem::path& file);
  // Parses text; `name` stands for the file name in messages; #include is relative to `dir`.
  static Dictionary parse(const std::string& text, const std::string& name = "<string>",
                          const std::filesystem::path& dir = ".");

  // Where this dictionary came from: file, line of its opening, and its scoped name
  // ("system/setupDict" or "system/setupDict/geometry/tank") for messages.
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& name() const { return name_; }

  // Keys in the order they appear (FoamFile header excluded).
  std::vector<std::string> keys() const;
  bool found(const std::string& key) const;
  bool isDict(const std::string& key) const;
  const Entry* entry(const std::string& key) const;  // nullptr if absent; marks nothing used
  int lineOf(const std::string& key) const;          // line of the key, or of the dictionary

  const Dictionary& subDict(const std::string& key) const;  // error if absent or not a dict
  const Dictionary* subDictPtr(const std::string& key) const;  // nullptr if absent

  // Typed look-ups; the plain form is an error when the key is missing, the *Or form gives
  // the default. Each marks the key used.
  double getScalar(const std::string& key) const;
  double getScalarOr(const std::string& key, double def) const;
  label getLabel(const std::string& key) const;
  label getLabelOr(const std::string& key, label def) const;
  std::string getWord(const std::string& key) const;  // a word or a quoted string
  std::string getWordOr(const std::string& key, const std::string& def) const;
  // A word that must be one of `valid`: "Unknown kernel 'x'; valid: a b".
  std::string getChoice(const std::string& key, const std::vector<std::string>& valid) const;
  std::string getChoiceOr(const std::string& key, const std::vector<std::string>& valid,
                          const std::string& def) const;
  bool getBool(const std::string& key) const;  // yes/no on/off true/false 1/0
  bool getBoolOr(const std::string& key, bool def) const;
  Vec3 getVector(const std::string& key) const;  // (x y z)
  Vec3 getVectorOr(const std::string& key, const Vec3& def) const;
  std::vector<double> getScalarList(const std::string& key) const;  // (a b c) or N(a b c)
  std::vector<std::string> getWordList(const std::string& key) const;
  std::vector<Vec3> getVectorList(const std::string& key) const;    // ((x y z) (x y z))
  // A list of dictionaries: ( { ... } { ... } ) or ( name { ... } name { ... } ); in the
  // second form each dictionary's name() ends with its name.
  std::vector<Dictionary> getDictList(const std::string& key) const;
  const std::vector<Token>& getTokens(const std::string& key) const;

  // Throws FatalIOError at the key's line (or the dictionary's when the key is absent).
  [[noreturn]] void error(const std::string& key, const std::string& message) const;

  // Keys (recursively) that no look-up has touched, as "file:line: key 'a/b' is not used".
  std::vector<std::string> unusedKeys() const;
  void warnUnused(std::ostream& os) const;  // one "Warning: ..." line per unused key

  // Programmatic building (for tests and for programs that write dictionaries).
  void set(const std::string& key, const std::string& valueText);  // parsed as a value
  void setDict(const std::string& key, const Dictionary& d);

 private:
  std::string file_, name_;
  int line_ = 0;
  std::vector<Entry> entries_;
  Dictionary* parent_ = nullptr;  // for $name and $.. scoping while parsing
  friend class DictionaryParser;
};

}  // namespace sph
