#include "core/DictionaryParser.hpp"

#include <fstream>
#include <sstream>

#include "core/Tokenizer.hpp"

namespace sph {

namespace {

constexpr int maxIncludeDepth = 32;

std::string lineText(int line) { return "line " + std::to_string(line); }

}  // namespace

DictionaryParser::DictionaryParser(const std::vector<Token>& tokens, std::filesystem::path dir,
                                   int includeDepth)
    : tokens_(tokens), dir_(std::move(dir)), includeDepth_(includeDepth) {}

void DictionaryParser::parseAll(Dictionary& d) { body(d, nullptr); }

std::size_t DictionaryParser::parseBraced(Dictionary& d, std::size_t pos) {
  pos_ = pos + 1;
  body(d, &tokens_[pos]);
  return pos_;
}

void DictionaryParser::parseFile(Dictionary& d, const std::filesystem::path& file, int includeDepth) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw FatalIOError(file.string(), 0, "", "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  const std::vector<Token> tokens = tokenize(text.str(), file.string());
  DictionaryParser(tokens, file.parent_path(), includeDepth).parseAll(d);
}

void DictionaryParser::body(Dictionary& d, const Token* open) {
  for (;;) {
    if (atEnd()) {
      if (open)
        throw FatalIOError(open->file, open->line, "", "unbalanced braces: '{' opened here is never closed");
      return;
    }
    const Token& t = tokens_[pos_++];
    if (t.kind == Token::Kind::punct) {
      if (t.text == "}") {
        if (open) return;
        throw FatalIOError(t.file, t.line, "", "unbalanced braces: '}' without a matching '{'");
      }
      if (t.text == ";") continue;  // a stray ';' is harmless (OpenFOAM accepts it)
      throw FatalIOError(t.file, t.line, "", "expected a keyword, found '" + t.text + "'");
    }
    if (t.kind == Token::Kind::number)
      throw FatalIOError(t.file, t.line, "", "expected a keyword, found the number '" + t.text + "'");
    if (t.kind == Token::Kind::word && t.text[0] == '#') {
      directive(d, t);
      continue;
    }
    if (isMacro(t)) {
      mergeMacro(d, t);
      continue;
    }

    Entry e;
    e.keyword = t.text;
    e.file = t.file;
    e.line = t.line;
    if (!atEnd() && isPunct(tokens_[pos_], '{')) {
      const Token& brace = tokens_[pos_++];
      auto sub = std::make_shared<Dictionary>();
      sub->file_ = t.file;
      sub->line_ = t.line;
      sub->name_ = d.name_ + "/" + t.text;
      sub->parent_ = &d;
      body(*sub, &brace);
      e.dict = std::move(sub);
    } else {
      std::shared_ptr<Dictionary> asDict;
      e.tokens = expand(d, t.text, readValue(t), asDict);
      if (asDict) {  // key $dict; copies the dictionary
        asDict->file_ = t.file;
        asDict->line_ = t.line;
        rename(*asDict, d.name_ + "/" + t.text);
        e.dict = std::move(asDict);
        e.tokens.clear();
      }
    }
    addEntry(d, std::move(e));
  }
}

void DictionaryParser::directive(Dictionary& d, const Token& t) {
  const bool optional = t.text == "#includeIfPresent" || t.text == "#sinclude";
  if (t.text != "#include" && !optional)
    throw FatalIOError(t.file, t.line, "", "unsupported directive '" + t.text + "'");
  if (atEnd() || (tokens_[pos_].kind != Token::Kind::string && tokens_[pos_].kind != Token::Kind::word))
    throw FatalIOError(t.file, t.line, "", t.text + " expects a file name in quotes");
  const Token& name = tokens_[pos_++];
  if (!atEnd() && isPunct(tokens_[pos_], ';')) ++pos_;
  std::filesystem::path file = name.text;
  if (file.is_relative()) file = (dir_ / file).lexically_normal();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    if (optional) return;
    throw FatalIOError(
        t.file, t.line, "",
        "cannot find the #include file \"" + name.text + "\" (looked for " + file.string() + ")");
  }
  if (includeDepth_ >= maxIncludeDepth)
    throw FatalIOError(t.file, t.line, "", "#include nested too deeply (an include cycle?)");
  parseFile(d, file, includeDepth_ + 1);
}

// `$d;` alone as an entry merges dictionary d's entries.
void DictionaryParser::mergeMacro(Dictionary& d, const Token& t) {
  const Entry* src = findMacro(d, t.text.substr(1));
  if (!src) throw FatalIOError(t.file, t.line, "", "unknown macro '" + t.text + "'");
  if (!src->dict)
    throw FatalIOError(
        t.file, t.line, "",
        "macro '" + t.text + "' as an entry must name a dictionary, but '" + src->keyword + "' is a value");
  Dictionary copy(*src->dict);
  markUsed(*src);
  for (Entry& e : copy.entries_) {
    markUsed(e, false);
    if (e.dict) rename(*e.dict, d.name_ + "/" + e.keyword);
    addEntry(d, std::move(e));
  }
  if (!atEnd() && isPunct(tokens_[pos_], ';')) ++pos_;
}

std::vector<Token> DictionaryParser::readValue(const Token& key) {
  const std::string& k = key.text;
  std::vector<Token> v;
  std::vector<const Token*> open;
  auto missingSemicolon = [&](const std::string& why) {
    throw FatalIOError(v.back().file, v.back().line, k, "missing ';' at the end of the entry (" + why + ")");
  };
  auto noValue = [&]() { throw FatalIOError(key.file, key.line, k, "key without value"); };
  for (;;) {
    if (atEnd()) {
      if (!open.empty())
        throw FatalIOError(open.back()->file, open.back()->line, k,
                           "unbalanced parentheses: '" + open.back()->text + "' opened here is never closed");
      if (v.empty()) noValue();
      missingSemicolon("end of input");
    }
    const Token& t = tokens_[pos_];
    if (t.kind == Token::Kind::punct) {
      const char c = t.text[0];
      if (c == ';') {
        if (open.empty()) {
          ++pos_;
          if (v.empty()) noValue();
          return v;
        }
        if (!isPunct(*open.back(), '{'))
          throw FatalIOError(open.back()->file, open.back()->line, k,
                             "unbalanced parentheses: '" + open.back()->text +
                                 "' opened here is not closed before the ';' on " + lineText(t.line));
      } else if (c == '(' || c == '[' || c == '{') {
        // '{' at the outer level only in a uniform list N{value}
        if (c == '{' && open.empty() && !(v.size() == 1 && v[0].kind == Token::Kind::number)) {
          if (v.empty()) noValue();
          missingSemicolon("found '{' on " + lineText(t.line));
        }
        open.push_back(&t);
      } else {
        if (open.empty()) {
          if (c == '}') {
            if (v.empty()) noValue();
            missingSemicolon("found '}' on " + lineText(t.line));
          }
          throw FatalIOError(t.file, t.line, k,
                             std::string("unbalanced parentheses: '") + c + "' without a matching '('");
        }
        const char o = open.back()->text[0];
        const char want = o == '(' ? ')' : o == '[' ? ']' : '}';
        if (c != want)
          throw FatalIOError(open.back()->file, open.back()->line, k,
                             std::string("unbalanced brackets: '") + o + "' opened here is closed by '" + c +
                                 "' on " + lineText(t.line));
        open.pop_back();
      }
    } else if (t.kind == Token::Kind::word) {
      // A word starting a new line at the outer level is taken as the next key.
      if (open.empty() && !v.empty() && t.line > v.back().line)
        missingSemicolon("found '" + t.text + "' on " + lineText(t.line));
      if (t.text[0] == '#')
        throw FatalIOError(t.file, t.line, k, "directive '" + t.text + "' inside a value is not supported");
    }
    v.push_back(t);
    ++pos_;
  }
}

std::vector<Token> DictionaryParser::expand(const Dictionary& d, const std::string& key,
                                            const std::vector<Token>& v,
                                            std::shared_ptr<Dictionary>& asDict) const {
  std::vector<Token> out;
  out.reserve(v.size());
  for (const Token& t : v) {
    if (!isMacro(t)) {
      out.push_back(t);
      continue;
    }
    const Entry* src = findMacro(d, t.text.substr(1));
    if (!src) throw FatalIOError(t.file, t.line, key, "unknown macro '" + t.text + "'");
    if (src->dict) {
      if (v.size() == 1) {
        asDict = std::make_shared<Dictionary>(*src->dict);
        for (Entry& e : asDict->entries_) markUsed(e, false);
      } else {  // inside a value, OpenFOAM splices the dictionary's contents
        for (Token s : contentTokens(*src->dict)) {
          s.file = t.file;
          s.line = t.line;
          out.push_back(std::move(s));
        }
      }
    } else {
      for (Token s : src->tokens) {
        s.file = t.file;
        s.line = t.line;
        out.push_back(std::move(s));
      }
    }
    markUsed(*src);
  }
  return out;
}

const Entry* DictionaryParser::local(const Dictionary& d, const std::string& key) {
  for (const Entry& e : d.entries_)
    if (e.keyword == key) return &e;
  return nullptr;
}

// OpenFOAM v1912's dictionary::csearchDotScoped: a plain name searches outward; a dotted one
// is non-recursive, leading dots go up one level each, and keys containing dots are tried too.
const Entry* DictionaryParser::dotted(const Dictionary& d, const std::string& key, bool outward) {
  std::size_t pos = key.find('.');
  if (pos == std::string::npos) {
    for (const Dictionary* s = &d; s; s = outward ? s->parent_ : nullptr)
      if (const Entry* e = local(*s, key)) return e;
    return nullptr;
  }
  if (pos == 0) {
    const Dictionary* p = &d;
    std::size_t i = 1;
    for (; i < key.size() && key[i] == '.'; ++i) {
      p = p->parent_;
      if (!p) return nullptr;
    }
    return dotted(*p, key.substr(i), false);
  }
  const Entry* first = local(d, key.substr(0, pos));
  while (!(first && first->dict)) {
    pos = key.find('.', pos + 1);
    first = local(d, key.substr(0, pos));
    if (pos == std::string::npos) return first;
  }
  return dotted(*first->dict, key.substr(pos), false);
}

const Entry* DictionaryParser::findMacro(const Dictionary& scope, const std::string& name) {
  if (!name.empty() && name[0] == ':') {
    const Dictionary* top = &scope;
    while (top->parent_) top = top->parent_;
    return dotted(*top, name.substr(1), false);
  }
  return dotted(scope, name, true);
}

void DictionaryParser::addEntry(Dictionary& d, Entry e) {
  for (Entry& old : d.entries_) {
    if (old.keyword != e.keyword) continue;
    if (old.dict && e.dict) {  // OpenFOAM's default #inputMode merge
      for (Entry& sub : e.dict->entries_) addEntry(*old.dict, std::move(sub));
    } else {
      old = std::move(e);  // last wins, in the first one's place
    }
    return;
  }
  if (e.keyword == "FoamFile") markUsed(e);
  d.entries_.push_back(std::move(e));
}

void DictionaryParser::rename(Dictionary& d, const std::string& name) {
  d.name_ = name;
  for (Entry& e : d.entries_)
    if (e.dict) rename(*e.dict, name + "/" + e.keyword);
}

void DictionaryParser::clearParents(Dictionary& d) {
  d.parent_ = nullptr;
  for (Entry& e : d.entries_)
    if (e.dict) clearParents(*e.dict);
}

std::vector<Token> DictionaryParser::contentTokens(const Dictionary& d) {
  std::vector<Token> out;
  auto punct = [&](const char* p, const Entry& e) {
    out.push_back(Token{Token::Kind::punct, p, 0, e.file, e.line});
  };
  for (const Entry& e : d.entries_) {
    out.push_back(Token{Token::Kind::word, e.keyword, 0, e.file, e.line});
    if (e.dict) {
      punct("{", e);
      for (Token& t : contentTokens(*e.dict)) out.push_back(std::move(t));
      punct("}", e);
    } else {
      out.insert(out.end(), e.tokens.begin(), e.tokens.end());
      punct(";", e);
    }
  }
  return out;
}

void DictionaryParser::markUsed(const Entry& e, bool used) {
  e.used = used;
  if (e.dict)
    for (const Entry& sub : e.dict->entries_) markUsed(sub, used);
}

}  // namespace sph
