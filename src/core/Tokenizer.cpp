#include "core/Tokenizer.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>

namespace sph {

namespace {

bool isSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isPunctChar(char c) {
  return c == '(' || c == ')' || c == '[' || c == ']' || c == '{' || c == '}' || c == ';';
}
// Characters that end a word (OpenFOAM's word::valid, plus the brackets).
bool endsWord(char c) {
  return isSpace(c) || c == '"' || c == '\'' || c == '/' || c == ';' || c == '{' || c == '}' || c == '[' ||
         c == ']';
}

class Tokenizer {
 public:
  Tokenizer(const std::string& text, const std::string& file) : s_(text), file_(file) {}

  std::vector<Token> run() {
    std::vector<Token> out;
    while (skipSpaceAndComments()) {
      const char c = s_[i_];
      Token t;
      t.file = file_;
      t.line = line_;
      if (c == '"') {
        t.kind = Token::Kind::string;
        t.text = readString();
      } else if (isPunctChar(c)) {
        t.kind = Token::Kind::punct;
        t.text = std::string(1, c);
        ++i_;
      } else if (c == '$' && i_ + 1 < s_.size() && s_[i_ + 1] == '{') {
        t.text = readBracedMacro();
      } else if (startsNumber()) {
        readNumberOrWord(t);
      } else if (c == '/') {  // a lone '/' (OpenFOAM's divide punctuation) stays a token
        t.text.assign(1, '/');
        ++i_;
      } else {
        t.text = readWord();
        if (t.text.empty()) fail(line_, "unexpected character '" + std::string(1, c) + "'");
      }
      out.push_back(std::move(t));
    }
    return out;
  }

 private:
  [[noreturn]] void fail(int line, const std::string& message) const {
    throw FatalIOError(file_, line, "", message);
  }

  // Skips blanks and comments; false at the end of the text.
  bool skipSpaceAndComments() {
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (c == '\n') {
        ++line_;
        ++i_;
      } else if (isSpace(c)) {
        ++i_;
      } else if (c == '/' && i_ + 1 < s_.size() && s_[i_ + 1] == '/') {
        while (i_ < s_.size() && s_[i_] != '\n') ++i_;
      } else if (c == '/' && i_ + 1 < s_.size() && s_[i_ + 1] == '*') {
        const int open = line_;
        i_ += 2;
        for (;;) {
          if (i_ + 1 >= s_.size()) fail(open, "unterminated comment: '/*' opened here is never closed");
          if (s_[i_] == '*' && s_[i_ + 1] == '/') break;
          if (s_[i_] == '\n') ++line_;
          ++i_;
        }
        i_ += 2;
      } else {
        return true;
      }
    }
    return false;
  }

  std::string readString() {
    const int open = line_;
    std::string out;
    ++i_;
    for (;;) {
      if (i_ >= s_.size()) fail(open, "unterminated string: '\"' opened here is never closed");
      const char c = s_[i_++];
      if (c == '"') return out;
      if (c == '\n') fail(open, "unterminated string: end of line inside \"" + out + "\"");
      if (c == '\\' && i_ < s_.size()) {
        const char n = s_[i_];
        if (n == '"') {
          out += '"';
          ++i_;
          continue;
        }
        if (n == '\n') {  // line continuation
          ++line_;
          ++i_;
          continue;
        }
      }
      out += c;
    }
  }

  std::string readBracedMacro() {
    const std::size_t close = s_.find('}', i_);
    const std::size_t nl = s_.find('\n', i_);
    if (close == std::string::npos || (nl != std::string::npos && nl < close))
      fail(line_, "unterminated macro: '${' without '}'");
    std::string name = s_.substr(i_ + 2, close - i_ - 2);
    if (name.empty()) fail(line_, "empty macro name '${}'");
    i_ = close + 1;
    return "$" + name;
  }

  // A word may hold balanced parentheses, as OpenFOAM's div(phi,U).
  std::string readWord() {
    const std::size_t start = i_;
    int depth = 0;
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (endsWord(c)) break;
      if (c == '(') {
        if (i_ == start) break;
        ++depth;
      } else if (c == ')') {
        if (depth == 0) break;
        --depth;
      }
      ++i_;
    }
    return s_.substr(start, i_ - start);
  }

  bool startsNumber() const {
    auto at = [&](std::size_t k) { return i_ + k < s_.size() ? s_[i_ + k] : '\0'; };
    const char c = at(0);
    if (isDigit(c)) return true;
    if (c == '.') return isDigit(at(1));
    if (c == '+' || c == '-') return isDigit(at(1)) || (at(1) == '.' && isDigit(at(2)));
    return false;
  }

  // Numbers stop at '(' so that a counted list 3(1 2 3) reads as 3 and a list; "2D" stays a word.
  void readNumberOrWord(Token& t) {
    const std::size_t start = i_;
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (isDigit(c) || c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-')
        ++i_;
      else
        break;
    }
    if (i_ < s_.size() && !endsWord(s_[i_]) && s_[i_] != '(' && s_[i_] != ')') {
      i_ = start;
      t.text = readWord();
      return;
    }
    t.text = s_.substr(start, i_ - start);
    char* end = nullptr;
    const double v = std::strtod(t.text.c_str(), &end);
    if (end == t.text.c_str() + t.text.size()) {
      t.kind = Token::Kind::number;
      t.number = v;
    }
  }

  const std::string& s_;
  std::string file_;
  std::size_t i_ = 0;
  int line_ = 1;
};

}  // namespace

std::vector<Token> tokenize(const std::string& text, const std::string& file) {
  return Tokenizer(text, file).run();
}

std::string tokensText(const std::vector<Token>& tokens, std::size_t begin, std::size_t end,
                       std::size_t maxChars) {
  std::string out;
  end = std::min(end, tokens.size());
  for (std::size_t k = begin; k < end; ++k) {
    const Token& t = tokens[k];
    const bool open = k > begin && (isPunct(tokens[k - 1], '(') || isPunct(tokens[k - 1], '['));
    const bool close = isPunct(t, ')') || isPunct(t, ']') || isPunct(t, ';');
    if (k > begin && !open && !close) out += ' ';
    out += t.kind == Token::Kind::string ? '"' + t.text + '"' : t.text;
    if (out.size() > maxChars) {
      out.resize(maxChars);
      out += "...";
      break;
    }
  }
  return out;
}

}  // namespace sph
