#include "core/Dictionary.hpp"

#include <algorithm>
#include <ostream>

#include "core/DictionaryParser.hpp"
#include "core/Tokenizer.hpp"

namespace sph {

namespace {

using Kind = Token::Kind;

bool isInteger(const std::string& s) {
  std::size_t i = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
  if (i >= s.size()) return false;
  for (; i < s.size(); ++i)
    if (s[i] < '0' || s[i] > '9') return false;
  return true;
}

bool isWordLike(const Token& t) { return t.kind == Kind::string || (t.kind == Kind::word && t.text != "/"); }

[[noreturn]] void badValue(const Entry& e, const std::string& expected, const std::string& hint = "") {
  throw FatalIOError(e.file, e.line, e.keyword,
                     "expected " + expected + ", found '" + tokensText(e.tokens) + "'" + hint);
}

bool readNumber(const std::vector<Token>& t, std::size_t& i, double& v) {
  if (i >= t.size() || t[i].kind != Kind::number) return false;
  v = t[i++].number;
  return true;
}

bool readWordToken(const std::vector<Token>& t, std::size_t& i, std::string& v) {
  if (i >= t.size() || !isWordLike(t[i])) return false;
  v = t[i++].text;
  return true;
}

bool readVec(const std::vector<Token>& t, std::size_t& i, Vec3& v) {
  if (i + 4 >= t.size() || !isPunct(t[i], '(') || !isPunct(t[i + 4], ')')) return false;
  for (int c = 0; c < 3; ++c) {
    if (t[i + 1 + c].kind != Kind::number) return false;
    v[c] = t[i + 1 + c].number;
  }
  i += 5;
  return true;
}

// The element at t[at] as text: one token, or a parenthesised group.
std::string elementText(const std::vector<Token>& t, std::size_t at) {
  std::size_t end = at + 1;
  if (isPunct(t[at], '(')) {
    int depth = 0;
    for (end = at; end < t.size(); ++end) {
      if (isPunct(t[end], '(')) ++depth;
      if (isPunct(t[end], ')') && --depth == 0) break;
    }
    end = std::min(end + 1, t.size());
  }
  return tokensText(t, at, end, 40);
}

// Reads a count N before '(' (or before '{' for the uniform form N{value}).
std::optional<label> readCount(const std::vector<Token>& t, std::size_t& i) {
  if (t.size() >= 2 && t[0].kind == Kind::number && isInteger(t[0].text) &&
      (isPunct(t[1], '(') || isPunct(t[1], '{'))) {
    i = 1;
    return std::stoll(t[0].text);
  }
  return std::nullopt;
}

// (a b c), N(a b c) or N{a}; `elem` reads one element at t[i] and advances i.
template <class T, class ReadElem>
std::vector<T> readList(const Entry& e, const std::string& what, const std::string& elemWhat, ReadElem elem) {
  const std::vector<Token>& t = e.tokens;
  std::size_t i = 0;
  const std::optional<label> count = readCount(t, i);
  if (count && isPunct(t[i], '{')) {
    ++i;
    T v{};
    if (!elem(t, i, v) || i + 1 != t.size() || !isPunct(t[i], '}') || *count < 0) badValue(e, what);
    return std::vector<T>(static_cast<std::size_t>(*count), v);
  }
  if (i >= t.size() || !isPunct(t[i], '(')) badValue(e, what);
  ++i;
  std::vector<T> out;
  for (;;) {
    if (i >= t.size()) badValue(e, what);
    if (isPunct(t[i], ')')) {
      ++i;
      break;
    }
    const std::size_t at = i;
    T v{};
    if (!elem(t, i, v))
      throw FatalIOError(t[at].file, t[at].line, e.keyword,
                         "element " + std::to_string(out.size()) + " of the list: expected " + elemWhat +
                             ", found '" + elementText(t, at) + "'");
    out.push_back(v);
  }
  if (i != t.size()) badValue(e, what);
  if (count && *count != static_cast<label>(out.size()))
    throw FatalIOError(e.file, e.line, e.keyword,
                       "the list's count says " + std::to_string(*count) + " but it has " +
                           std::to_string(out.size()) + " elements");
  return out;
}

void collectUnused(const Dictionary& d, const std::string& prefix, std::vector<std::string>& out) {
  for (const std::string& key : d.keys()) {
    const Entry* e = d.entry(key);
    const std::string path = prefix + key;
    if (!e->used)
      out.push_back(e->file + ":" + std::to_string(e->line) + ": key '" + path + "' is not used");
    else if (e->dict)
      collectUnused(*e->dict, path + "/", out);
  }
}

}  // namespace

Dictionary::Dictionary(const Dictionary& o)
    : file_(o.file_), name_(o.name_), line_(o.line_), entries_(o.entries_), parent_(nullptr) {
  for (Entry& e : entries_)
    if (e.dict) e.dict = std::make_shared<Dictionary>(*e.dict);
}

Dictionary& Dictionary::operator=(const Dictionary& o) {
  if (this != &o) *this = Dictionary(o);
  return *this;
}

Dictionary Dictionary::read(const std::filesystem::path& file) {
  Dictionary d;
  d.file_ = d.name_ = file.string();
  DictionaryParser::parseFile(d, file, 0);
  DictionaryParser::clearParents(d);
  return d;
}

Dictionary Dictionary::parse(const std::string& text, const std::string& name,
                             const std::filesystem::path& dir) {
  Dictionary d;
  d.file_ = d.name_ = name;
  const std::vector<Token> tokens = tokenize(text, name);
  DictionaryParser(tokens, dir).parseAll(d);
  DictionaryParser::clearParents(d);
  return d;
}

std::vector<std::string> Dictionary::keys() const {
  std::vector<std::string> out;
  out.reserve(entries_.size());
  for (const Entry& e : entries_)
    if (e.keyword != "FoamFile") out.push_back(e.keyword);
  return out;
}

bool Dictionary::found(const std::string& key) const { return entry(key) != nullptr; }

bool Dictionary::isDict(const std::string& key) const {
  const Entry* e = entry(key);
  return e && e->dict;
}

const Entry* Dictionary::entry(const std::string& key) const {
  for (const Entry& e : entries_)
    if (e.keyword == key) return &e;
  return nullptr;
}

int Dictionary::lineOf(const std::string& key) const {
  const Entry* e = entry(key);
  return e ? e->line : line_;
}

const Dictionary& Dictionary::subDict(const std::string& key) const {
  const Dictionary* d = subDictPtr(key);
  if (!d) throw FatalIOError(file_, line_, key, "sub-dictionary missing from dictionary '" + name_ + "'");
  return *d;
}

const Dictionary* Dictionary::subDictPtr(const std::string& key) const {
  const Entry* e = entry(key);
  if (!e) return nullptr;
  if (!e->dict) badValue(*e, "a sub-dictionary { ... }");
  e->used = true;
  return e->dict.get();
}

// The entry of a value (not a sub-dictionary); marks it used.
static const Entry& valueEntry(const Dictionary& d, const std::string& key, const std::string& expected) {
  const Entry* e = d.entry(key);
  if (!e)
    throw FatalIOError(d.file(), d.line(), key,
                       "missing from dictionary '" + d.name() + "' (expected " + expected + ")");
  e->used = true;
  if (e->dict) throw FatalIOError(e->file, e->line, key, "expected " + expected + ", found a sub-dictionary");
  return *e;
}

double Dictionary::getScalar(const std::string& key) const {
  const Entry& e = valueEntry(*this, key, "a number");
  if (e.tokens.size() != 1 || e.tokens[0].kind != Kind::number) badValue(e, "a number");
  return e.tokens[0].number;
}

double Dictionary::getScalarOr(const std::string& key, double def) const {
  return found(key) ? getScalar(key) : def;
}

label Dictionary::getLabel(const std::string& key) const {
  const Entry& e = valueEntry(*this, key, "an integer");
  if (e.tokens.size() != 1 || e.tokens[0].kind != Kind::number || !isInteger(e.tokens[0].text))
    badValue(e, "an integer");
  try {
    return std::stoll(e.tokens[0].text);
  } catch (const std::out_of_range&) {
    badValue(e, "an integer in range");
  }
}

label Dictionary::getLabelOr(const std::string& key, label def) const {
  return found(key) ? getLabel(key) : def;
}

std::string Dictionary::getWord(const std::string& key) const {
  const Entry& e = valueEntry(*this, key, "a word");
  if (e.tokens.size() != 1 || !isWordLike(e.tokens[0])) {
    bool slash = false;
    for (const Token& t : e.tokens) slash = slash || t.text == "/";
    badValue(e, "a word", slash ? " (write file names in quotes: \"a/b\")" : "");
  }
  return e.tokens[0].text;
}

std::string Dictionary::getWordOr(const std::string& key, const std::string& def) const {
  return found(key) ? getWord(key) : def;
}

std::string Dictionary::getChoice(const std::string& key, const std::vector<std::string>& valid) const {
  std::string w = getWord(key);
  for (const std::string& v : valid)
    if (v == w) return w;
  error(key, "Unknown " + key + " '" + w + "'; valid: " + joinNames(valid));
}

std::string Dictionary::getChoiceOr(const std::string& key, const std::vector<std::string>& valid,
                                    const std::string& def) const {
  return found(key) ? getChoice(key, valid) : def;
}

bool Dictionary::getBool(const std::string& key) const {
  static const char* what = "a bool (yes/no, on/off, true/false, 1/0)";
  const Entry& e = valueEntry(*this, key, what);
  if (e.tokens.size() == 1) {
    const std::string& w = e.tokens[0].text;
    if (w == "yes" || w == "on" || w == "true" || w == "1") return true;
    if (w == "no" || w == "off" || w == "false" || w == "0") return false;
  }
  badValue(e, what);
}

bool Dictionary::getBoolOr(const std::string& key, bool def) const { return found(key) ? getBool(key) : def; }

Vec3 Dictionary::getVector(const std::string& key) const {
  const Entry& e = valueEntry(*this, key, "a vector (x y z)");
  Vec3 v;
  std::size_t i = 0;
  if (!readVec(e.tokens, i, v) || i != e.tokens.size()) badValue(e, "a vector (x y z)");
  return v;
}

Vec3 Dictionary::getVectorOr(const std::string& key, const Vec3& def) const {
  return found(key) ? getVector(key) : def;
}

std::vector<double> Dictionary::getScalarList(const std::string& key) const {
  const Entry& e = valueEntry(*this, key, "a list of numbers (a b c)");
  return readList<double>(e, "a list of numbers (a b c)", "a number", readNumber);
}

std::vector<std::string> Dictionary::getWordList(const std::string& key) const {
  const Entry& e = valueEntry(*this, key, "a list of words (a b c)");
  return readList<std::string>(e, "a list of words (a b c)", "a word", readWordToken);
}

std::vector<Vec3> Dictionary::getVectorList(const std::string& key) const {
  const Entry& e = valueEntry(*this, key, "a list of vectors ((x y z) (x y z))");
  return readList<Vec3>(e, "a list of vectors ((x y z) (x y z))", "a vector (x y z)", readVec);
}

std::vector<Dictionary> Dictionary::getDictList(const std::string& key) const {
  static const char* what = "a list of dictionaries ( { ... } { ... } ) or ( name { ... } )";
  const Entry& e = valueEntry(*this, key, what);
  const std::vector<Token>& t = e.tokens;
  std::size_t i = 0;
  const std::optional<label> count = readCount(t, i);
  if (i >= t.size() || !isPunct(t[i], '(')) badValue(e, what);
  ++i;
  std::vector<Dictionary> out;
  for (;;) {
    if (i >= t.size()) badValue(e, what);
    if (isPunct(t[i], ')')) {
      ++i;
      break;
    }
    Dictionary d;
    d.line_ = t[i].line;
    d.name_ = name_ + "/" + key + "[" + std::to_string(out.size()) + "]";
    if (isWordLike(t[i]) && i + 1 < t.size() && isPunct(t[i + 1], '{')) {
      d.name_ = name_ + "/" + key + "/" + t[i].text;
      ++i;
    }
    if (!isPunct(t[i], '{'))
      throw FatalIOError(t[i].file, t[i].line, key,
                         "element " + std::to_string(out.size()) +
                             " of the list: expected '{' or 'name {', found '" + elementText(t, i) + "'");
    d.file_ = t[i].file;
    i = DictionaryParser(t, ".").parseBraced(d, i);
    DictionaryParser::clearParents(d);
    out.push_back(std::move(d));
  }
  if (i != t.size()) badValue(e, what);
  if (count && *count != static_cast<label>(out.size()))
    throw FatalIOError(e.file, e.line, key,
                       "the list's count says " + std::to_string(*count) + " but it has " +
                           std::to_string(out.size()) + " elements");
  return out;
}

const std::vector<Token>& Dictionary::getTokens(const std::string& key) const {
  return valueEntry(*this, key, "a value").tokens;
}

void Dictionary::error(const std::string& key, const std::string& message) const {
  const Entry* e = entry(key);
  if (e) throw FatalIOError(e->file, e->line, key, message);
  throw FatalIOError(file_, line_, key, message);
}

std::vector<std::string> Dictionary::unusedKeys() const {
  std::vector<std::string> out;
  collectUnused(*this, "", out);
  return out;
}

void Dictionary::warnUnused(std::ostream& os) const {
  for (const std::string& s : unusedKeys()) os << "Warning: " << s << '\n';
}

void Dictionary::set(const std::string& key, const std::string& valueText) {
  const std::vector<Token> tokens = tokenize(key + ' ' + valueText + "\n;", file_);
  Dictionary tmp;
  tmp.file_ = file_;
  tmp.name_ = name_;
  tmp.parent_ = this;  // macros in the value see this dictionary
  DictionaryParser(tokens, ".").parseAll(tmp);
  for (Entry& e : tmp.entries_) {
    e.line = 0;
    for (Token& t : e.tokens) t.line = 0;
    if (e.dict) DictionaryParser::clearParents(*e.dict);
    Entry* old = nullptr;
    for (Entry& o : entries_)
      if (o.keyword == e.keyword) old = &o;
    if (old)
      *old = std::move(e);
    else
      entries_.push_back(std::move(e));
  }
}

void Dictionary::setDict(const std::string& key, const Dictionary& d) {
  Entry e;
  e.keyword = key;
  e.file = d.file_.empty() ? file_ : d.file_;
  e.line = d.line_;
  e.dict = std::make_shared<Dictionary>(d);
  if (e.dict->file_.empty()) e.dict->file_ = file_;
  DictionaryParser::rename(*e.dict, name_ + "/" + key);
  for (Entry& o : entries_) {
    if (o.keyword == key) {
      o = std::move(e);
      return;
    }
  }
  entries_.push_back(std::move(e));
}

}  // namespace sph
