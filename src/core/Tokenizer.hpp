#pragma once
// Splits OpenFOAM dictionary text into tokens: words, numbers, quoted strings and the
// punctuation ( ) [ ] { } ;. Comments are dropped. Macros ($name, ${name}) and directives
// (#include) come out as words beginning with '$' or '#'.
#include <string>
#include <vector>

#include "core/Dictionary.hpp"

namespace sph {

// Throws FatalIOError for an unterminated comment or string (at the line where it opened).
std::vector<Token> tokenize(const std::string& text, const std::string& file);

inline bool isPunct(const Token& t, char c) {
  return t.kind == Token::Kind::punct && t.text.size() == 1 && t.text[0] == c;
}
inline bool isMacro(const Token& t) {
  return t.kind == Token::Kind::word && t.text.size() > 1 && t.text[0] == '$';
}

// Tokens written back as text ("(1 2 3)"), for messages; long texts are shortened.
std::string tokensText(const std::vector<Token>& tokens, std::size_t begin = 0,
                       std::size_t end = std::string::npos, std::size_t maxChars = 60);

}  // namespace sph
