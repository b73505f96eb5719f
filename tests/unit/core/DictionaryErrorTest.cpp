// Malformed dictionaries and bad values: every error names the right file and line.
#include <gtest/gtest.h>

#include <functional>

#include "TempCase.hpp"
#include "core/Dictionary.hpp"

using namespace sph;
using sph::test::TempCase;

namespace {

// Runs f, expects a FatalIOError at file:line whose text contains every part.
void expectIOError(const std::function<void()>& f, const std::string& file, int line,
                   std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "expected a FatalIOError at " << file << ":" << line;
  } catch (const FatalIOError& e) {
    EXPECT_EQ(e.file(), file) << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    const std::string what = e.what();
    const std::string where = line > 0 ? file + ":" + std::to_string(line) + ": " : file + ": ";
    EXPECT_EQ(what.rfind(where, 0), 0u) << what;
    for (const std::string& p : parts) EXPECT_NE(what.find(p), std::string::npos) << what << "\nlacks: " << p;
  }
}

void parseError(const std::string& text, int line, std::initializer_list<std::string> parts) {
  expectIOError([&] { Dictionary::parse(text, "case/system/testDict"); }, "case/system/testDict", line,
                parts);
}

const std::string header = sph::test::foamHeader;  // lines 1-7

}  // namespace

TEST(DictionaryError, MissingSemicolonBeforeTheNextKey) {
  parseError(header + "startTime 0;\nendTime 10\nwriteInterval 1;\n", 9,
             {"key 'endTime'", "missing ';'", "'writeInterval' on line 10"});
}

TEST(DictionaryError, MissingSemicolonBeforeClosingBrace) {
  parseError("solver\n{\n    tol 1e-6;\n    maxIter 5\n}\n", 4, {"key 'maxIter'", "missing ';'", "'}'"});
}

TEST(DictionaryError, MissingSemicolonAtEndOfFile) {
  parseError("a 1;\nb (1 2 3)\n", 2, {"key 'b'", "missing ';'", "end of input"});
}

TEST(DictionaryError, MissingSemicolonBeforeASubDictionary) {
  parseError("a 1\nb\n{\n}\n", 1, {"key 'a'", "missing ';'"});
}

TEST(DictionaryError, UnclosedBraceNamesWhereItOpened) {
  parseError(header + "geometry\n{\n    tank\n    {\n        type box;\n    }\n", 9,
             {"unbalanced braces", "'{' opened here is never closed"});
}

TEST(DictionaryError, ExtraClosingBrace) {
  parseError("a 1;\nb { c 2; }\n}\n", 3, {"unbalanced braces", "'}' without a matching '{'"});
}

TEST(DictionaryError, UnclosedParenthesisBeforeSemicolon) {
  parseError("a 1;\norigin (0 0 1;\nb 2;\n", 2, {"key 'origin'", "unbalanced parentheses", "'('"});
}

TEST(DictionaryError, UnclosedParenthesisAtEndOfFile) {
  parseError("points\n(\n    (0 0 0)\n    (1 0 0)\n", 2, {"key 'points'", "never closed"});
}

TEST(DictionaryError, ExtraOrMismatchedClosingParenthesis) {
  parseError("a 1;\nb (1 2));\n", 2, {"key 'b'", "')' without a matching '('"});
  parseError("a 1;\nb (1 2];\n", 2, {"key 'b'", "'(' opened here is closed by ']'"});
}

TEST(DictionaryError, UnknownMacroNamesFileLineAndMacro) {
  parseError(header + "depth 0.5;\norigin (0 0 $dpeth);\n", 9, {"key 'origin'", "unknown macro '$dpeth'"});
  parseError("a { b 1; }\nc $a.x;\n", 2, {"unknown macro '$a.x'"});
  parseError("a { b 1; }\nc { d $..b; }\n", 2, {"unknown macro '$..b'"});  // $.. is not recursive
  parseError("a { b { c 1; } }\nd { $a.b.d; }\n", 2, {"unknown macro '$a.b.d'"});
  parseError("x 1;\ns { $x; }\n", 2, {"'$x' as an entry must name a dictionary"});
}

TEST(DictionaryError, IncludeNotFoundNamesTheIncludingFileAndLine) {
  TempCase c;
  const auto inc = c.write("system/parts/walls", "beta 0.7;\n\n#include \"missing\"\n");
  const auto file = c.write("system/setupDict", header + "#include \"parts/walls\"\n");
  expectIOError([&] { Dictionary::read(file); }, inc.string(), 3,
                {"cannot find the #include file \"missing\"", (c.dir() / "system/parts/missing").string()});
}

TEST(DictionaryError, ErrorInsideAnIncludedFileNamesThatFile) {
  TempCase c;
  const auto inc = c.write("sub/inc", "a 1;\nb 2\n}\n");
  const auto file = c.write("d", "x { #include \"sub/inc\" }\n");
  expectIOError([&] { Dictionary::read(file); }, inc.string(), 2, {"key 'b'", "missing ';'"});
}

TEST(DictionaryError, WordWhereANumberIsExpected) {
  TempCase c;
  const auto file = c.write("system/controlDict", header + "startTime 0;\n\n\n\nendTime abc;\n");
  const Dictionary d = Dictionary::read(file);
  expectIOError([&] { d.getScalar("endTime"); }, file.string(), 12, {});
  try {
    d.getScalar("endTime");
  } catch (const FatalIOError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ":12: key 'endTime': expected a number, found 'abc'");
    EXPECT_EQ(e.key(), "endTime");
  }
}

TEST(DictionaryError, WrongTypes) {
  const Dictionary d = Dictionary::parse(
      "n 2.5;\nw 3;\nv (1 2);\nb maybe;\ns { a 1; }\nl (1 x 3);\n"
      "vl\n(\n    (0 0 0)\n    (1 0)\n);\nc 3(1 2);\nf constant/geometry/tank.stl;\n",
      "t");
  expectIOError([&] { d.getLabel("n"); }, "t", 1, {"key 'n'", "expected an integer, found '2.5'"});
  expectIOError([&] { d.getWord("w"); }, "t", 2, {"expected a word, found '3'"});
  expectIOError([&] { d.getVector("v"); }, "t", 3, {"key 'v'", "expected a vector (x y z), found '(1 2)'"});
  expectIOError([&] { d.getBool("b"); }, "t", 4, {"key 'b'", "expected a bool", "found 'maybe'"});
  expectIOError([&] { d.getScalar("s"); }, "t", 5, {"key 's'", "found a sub-dictionary"});
  expectIOError([&] { d.getScalarList("l"); }, "t", 6, {"element 1 of the list", "found 'x'"});
  expectIOError([&] { d.getVectorList("vl"); }, "t", 10, {"element 1 of the list", "(1 0)"});
  expectIOError([&] { d.getScalarList("c"); }, "t", 12, {"count says 3 but it has 2"});
  expectIOError([&] { d.getWord("f"); }, "t", 13, {"expected a word", "quotes"});
  expectIOError([&] { d.subDict("n"); }, "t", 1, {"expected a sub-dictionary"});
  expectIOError([&] { d.getDictList("v"); }, "t", 3, {"element 0 of the list", "expected '{'"});
}

TEST(DictionaryError, UnknownChoiceListsTheValidWords) {
  const Dictionary d = Dictionary::parse(header + "\nkernel wendland;\n", "constant/sphProperties");
  expectIOError(
      [&] {
        d.getChoice("kernel", {"WendlandC2", "cubicSpline"});
      },
      "constant/sphProperties", 9, {"Unknown kernel 'wendland'; valid: WendlandC2 cubicSpline"});
}

TEST(DictionaryError, MissingKeyNamesTheDictionary) {
  const Dictionary d =
      Dictionary::parse("a 1;\ngeometry\n{\n    tank { type box; }\n}\n", "system/setupDict");
  expectIOError([&] { d.getScalar("dx"); }, "system/setupDict", 0,
                {"key 'dx'", "missing from dictionary 'system/setupDict'"});
  const Dictionary& tank = d.subDict("geometry").subDict("tank");
  expectIOError([&] { tank.getVector("min"); }, "system/setupDict", 4,
                {"key 'min'", "missing from dictionary 'system/setupDict/geometry/tank'", "a vector"});
  expectIOError([&] { d.subDict("waves"); }, "system/setupDict", 0,
                {"key 'waves'", "sub-dictionary missing"});
}

TEST(DictionaryError, UnterminatedComment) {
  parseError(header + "a 1;\n/* started\n   but\nb 2;\n", 9, {"unterminated comment"});
}

TEST(DictionaryError, UnterminatedString) {
  parseError("a 1;\nname \"open\nb 2;\n", 2, {"unterminated string"});
  parseError("a 1;\n\nname \"open", 3, {"unterminated string"});
}

TEST(DictionaryError, KeyWithoutValue) {
  parseError("a 1;\nb;\n", 2, {"key 'b'", "key without value"});
  parseError("s\n{\n    a 1;\n    b\n}\n", 4, {"key 'b'", "key without value"});
  parseError("a 1;\nb", 2, {"key 'b'", "key without value"});
}

TEST(DictionaryError, BadKeywordsAndDirectives) {
  parseError("a 1;\n3 b;\n", 2, {"expected a keyword", "'3'"});
  parseError("a 1;\n(1 2);\n", 2, {"expected a keyword", "'('"});
  parseError("a 1;\n#calc \"1+2\"\n", 2, {"unsupported directive '#calc'"});
  parseError("a 1;\nb 'x';\n", 2, {"unexpected character"});
  parseError("a 1;\nb ${x;\n", 2, {"unterminated macro"});
  parseError("a (1\n#include \"x\"\n);\n", 2, {"directive '#include' inside a value"});
}

TEST(DictionaryError, ErrorsInsideAListOfDictionaries) {
  const Dictionary d = Dictionary::parse("zones\n(\n    { a 1; }\n    { b 2 }\n);\n", "w");
  expectIOError([&] { d.getDictList("zones"); }, "w", 4, {"key 'b'", "missing ';'"});
}

TEST(DictionaryError, UnreadableFile) {
  expectIOError([] { Dictionary::read("/nonexistent/controlDict"); }, "/nonexistent/controlDict", 0,
                {"cannot open"});
}
