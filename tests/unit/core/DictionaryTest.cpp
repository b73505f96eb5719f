#include <gtest/gtest.h>

#include <sstream>

#include "TempCase.hpp"
#include "core/Dictionary.hpp"

using namespace sph;
using sph::test::TempCase;

namespace {
std::vector<std::string> vecOf(std::initializer_list<const char*> l) { return {l.begin(), l.end()}; }
}  // namespace

TEST(Dictionary, HeaderIsSkippedFromKeysAndUnused) {
  const Dictionary d = Dictionary::parse(std::string(sph::test::foamHeader) + "a 1;\nb 2;\n", "sys/d");
  EXPECT_EQ(d.keys(), vecOf({"a", "b"}));
  EXPECT_TRUE(d.found("FoamFile"));
  EXPECT_EQ(d.lineOf("a"), 8);
  EXPECT_EQ(d.lineOf("b"), 9);
  EXPECT_EQ(d.getLabel("a") + d.getLabel("b"), 3);
  EXPECT_TRUE(d.unusedKeys().empty());
  EXPECT_EQ(d.file(), "sys/d");
  EXPECT_EQ(d.name(), "sys/d");
}

TEST(Dictionary, NumbersWordsAndStrings) {
  const Dictionary d = Dictionary::parse(
      "small 1e-6; g -9.81; half .5; n 42; neg -3; plus +2.5; w WendlandC2; s \"two words\";"
      " e \"a\\\"b\"; twoD 2D; scheme div(phi,U); big 1E+3;");
  EXPECT_DOUBLE_EQ(d.getScalar("small"), 1e-6);
  EXPECT_DOUBLE_EQ(d.getScalar("g"), -9.81);
  EXPECT_DOUBLE_EQ(d.getScalar("half"), 0.5);
  EXPECT_DOUBLE_EQ(d.getScalar("plus"), 2.5);
  EXPECT_DOUBLE_EQ(d.getScalar("big"), 1000);
  EXPECT_EQ(d.getLabel("n"), 42);
  EXPECT_EQ(d.getLabel("neg"), -3);
  EXPECT_DOUBLE_EQ(d.getScalar("n"), 42);  // an integer is a number too
  EXPECT_EQ(d.getWord("w"), "WendlandC2");
  EXPECT_EQ(d.getWord("s"), "two words");
  EXPECT_EQ(d.getWord("e"), "a\"b");
  EXPECT_EQ(d.getWord("twoD"), "2D");
  EXPECT_EQ(d.getWord("scheme"), "div(phi,U)");
  EXPECT_EQ(d.getTokens("s")[0].kind, Token::Kind::string);
}

TEST(Dictionary, MultiTokenValuesAndVectors) {
  const Dictionary d = Dictionary::parse("pair 0.5 0.6;\norigin (1 2.5 -3);\nmixed uniform (0 0 0);\n");
  const auto& t = d.getTokens("pair");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_DOUBLE_EQ(t[0].number, 0.5);
  EXPECT_DOUBLE_EQ(t[1].number, 0.6);
  EXPECT_EQ(t[1].line, 1);
  EXPECT_EQ(d.getVector("origin"), Vec3(1, 2.5, -3));
  EXPECT_EQ(d.getTokens("mixed").size(), 6u);
  EXPECT_EQ(d.getVectorOr("absent", Vec3(7, 8, 9)), Vec3(7, 8, 9));
}

TEST(Dictionary, NestedDictionariesHaveScopedNamesAndLines) {
  const Dictionary d = Dictionary::parse(
      "dx 0.01;\n"
      "geometry\n"
      "{\n"
      "    tank { type box; min (0 0 0); max (1 1 1); }\n"
      "    empty {}\n"
      "}\n",
      "system/setupDict");
  EXPECT_TRUE(d.isDict("geometry"));
  EXPECT_FALSE(d.isDict("dx"));
  const Dictionary& g = d.subDict("geometry");
  EXPECT_EQ(g.name(), "system/setupDict/geometry");
  EXPECT_EQ(g.line(), 2);
  const Dictionary& tank = g.subDict("tank");
  EXPECT_EQ(tank.name(), "system/setupDict/geometry/tank");
  EXPECT_EQ(tank.line(), 4);
  EXPECT_EQ(tank.file(), "system/setupDict");
  EXPECT_EQ(tank.getWord("type"), "box");
  EXPECT_EQ(tank.getVector("max"), Vec3(1, 1, 1));
  EXPECT_TRUE(g.subDict("empty").keys().empty());
  EXPECT_EQ(g.keys(), vecOf({"tank", "empty"}));
  EXPECT_EQ(d.subDictPtr("nothing"), nullptr);
  EXPECT_NE(d.subDictPtr("geometry"), nullptr);
}

TEST(Dictionary, ListsPlainCountedUniform) {
  const Dictionary d = Dictionary::parse(
      "s (1 2.5 3);\n"
      "c 3(1 2 3);\n"
      "u 4{0.5};\n"
      "e ();\n"
      "w (left right \"top side\");\n"
      "cw 2(a b);\n"
      "v ((0 0 0) (1 0 0));\n"
      "cv 2((0 0 1) (1 1 1));\n"
      "multi\n(\n    (0 0 0)\n    (0 1 0)\n    (0 2 0)\n);\n");
  EXPECT_EQ(d.getScalarList("s"), (std::vector<double>{1, 2.5, 3}));
  EXPECT_EQ(d.getScalarList("c"), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(d.getScalarList("u"), (std::vector<double>{0.5, 0.5, 0.5, 0.5}));
  EXPECT_TRUE(d.getScalarList("e").empty());
  EXPECT_EQ(d.getWordList("w"), vecOf({"left", "right", "top side"}));
  EXPECT_EQ(d.getWordList("cw"), vecOf({"a", "b"}));
  const auto v = d.getVectorList("v");
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[1], Vec3(1, 0, 0));
  EXPECT_EQ(d.getVectorList("cv")[0], Vec3(0, 0, 1));
  const auto m = d.getVectorList("multi");
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m[2], Vec3(0, 2, 0));
  EXPECT_EQ(d.lineOf("multi"), 9);
}

TEST(Dictionary, ListsOfDictionaries) {
  const Dictionary d = Dictionary::parse(
      "anon ( { a 1; } { a 2; b (1 2 3); } );\n"
      "named\n(\n    gauge1 { x 1.5; }\n    gauge2 { x 3.0; sub { y 1; } }\n);\n"
      "counted 1( { a 7; } );\n",
      "constant/waveProperties");
  const auto anon = d.getDictList("anon");
  ASSERT_EQ(anon.size(), 2u);
  EXPECT_EQ(anon[0].getLabel("a"), 1);
  EXPECT_EQ(anon[1].getScalarList("b").size(), 3u);
  EXPECT_EQ(anon[1].name(), "constant/waveProperties/anon[1]");
  const auto named = d.getDictList("named");
  ASSERT_EQ(named.size(), 2u);
  EXPECT_EQ(named[0].name(), "constant/waveProperties/named/gauge1");
  EXPECT_EQ(named[1].name(), "constant/waveProperties/named/gauge2");
  EXPECT_EQ(named[1].line(), 5);
  EXPECT_DOUBLE_EQ(named[1].getScalar("x"), 3.0);
  EXPECT_EQ(named[1].subDict("sub").name(), "constant/waveProperties/named/gauge2/sub");
  EXPECT_EQ(named[1].subDict("sub").getLabel("y"), 1);
  EXPECT_EQ(d.getDictList("counted")[0].getLabel("a"), 7);
}

TEST(Dictionary, CommentsAreSkippedAndLinesKept) {
  const Dictionary d = Dictionary::parse(
      "// a comment; with { braces\n"
      "a 1; // trailing\n"
      "/* block\n"
      "   over lines ( ; } */\n"
      "b /* inline */ 2;\n"
      "c (1 /* in a list */ 2); e 3;// end\n");
  EXPECT_EQ(d.keys(), vecOf({"a", "b", "c", "e"}));
  EXPECT_EQ(d.lineOf("b"), 5);
  EXPECT_EQ(d.getLabel("b"), 2);
  EXPECT_EQ(d.getScalarList("c").size(), 2u);
  EXPECT_EQ(d.lineOf("e"), 6);
}

TEST(Dictionary, BoolsChoicesAndDefaults) {
  const Dictionary d =
      Dictionary::parse("a yes; b no; c on; d off; e true; f false; g 1; h 0; kernel cubicSpline;");
  EXPECT_TRUE(d.getBool("a"));
  EXPECT_FALSE(d.getBool("b"));
  EXPECT_TRUE(d.getBool("c"));
  EXPECT_FALSE(d.getBool("d"));
  EXPECT_TRUE(d.getBool("e"));
  EXPECT_FALSE(d.getBool("f"));
  EXPECT_TRUE(d.getBool("g"));
  EXPECT_FALSE(d.getBool("h"));
  const std::vector<std::string> kernels{"WendlandC2", "cubicSpline"};
  EXPECT_EQ(d.getChoice("kernel", kernels), "cubicSpline");
  EXPECT_EQ(d.getChoiceOr("other", kernels, "WendlandC2"), "WendlandC2");
  EXPECT_TRUE(d.getBoolOr("absent", true));
  EXPECT_DOUBLE_EQ(d.getScalarOr("absent", 2.5), 2.5);
  EXPECT_EQ(d.getLabelOr("absent", 9), 9);
  EXPECT_EQ(d.getWordOr("absent", "x"), "x");
  // A default does not hide a bad value.
  EXPECT_THROW(d.getScalarOr("kernel", 1.0), FatalIOError);
}

TEST(Dictionary, LastDefinitionWinsAndDictionariesMerge) {
  const Dictionary d = Dictionary::parse(
      "a 1;\nb 2;\na 3;\n"
      "s { x 1; y 2; }\ns { y 5; z 6; }\n");
  EXPECT_EQ(d.keys(), vecOf({"a", "b", "s"}));
  EXPECT_EQ(d.getLabel("a"), 3);
  EXPECT_EQ(d.lineOf("a"), 3);
  const Dictionary& s = d.subDict("s");
  EXPECT_EQ(s.keys(), vecOf({"x", "y", "z"}));
  EXPECT_EQ(s.getLabel("y"), 5);
}

TEST(Dictionary, IncludeRelativeToTheIncludingFile) {
  TempCase c;
  c.write("system/include/common", "depth 0.6;\n#include \"../more/walls\"\n");
  c.write("system/more/walls", "wall { beta 0.7; }\n");
  c.write("system/tankParts", "length 10;\n");
  const auto file = c.write("system/setupDict", std::string(sph::test::foamHeader) +
                                                    "#include \"include/common\"\n"
                                                    "tank\n{\n    #include \"tankParts\"\n    width 2;\n}\n"
                                                    "origin (0 0 $depth);\n");
  const Dictionary d = Dictionary::read(file);
  EXPECT_EQ(d.keys(), vecOf({"depth", "wall", "tank", "origin"}));
  EXPECT_DOUBLE_EQ(d.getScalar("depth"), 0.6);
  EXPECT_DOUBLE_EQ(d.subDict("wall").getScalar("beta"), 0.7);
  EXPECT_EQ(d.subDict("tank").getLabel("length"), 10);
  EXPECT_EQ(d.subDict("tank").getLabel("width"), 2);
  EXPECT_EQ(d.getVector("origin"), Vec3(0, 0, 0.6));
  // Entries remember the file they came from.
  EXPECT_EQ(std::filesystem::path(d.entry("depth")->file), (c.dir() / "system/include/common"));
  EXPECT_EQ(d.entry("depth")->line, 1);
  EXPECT_EQ(std::filesystem::path(d.entry("wall")->file), (c.dir() / "system/more/walls"));
  EXPECT_EQ(d.subDict("tank").entry("width")->line, 12);
  EXPECT_EQ(d.file(), file.string());
  EXPECT_TRUE(d.unusedKeys().empty());
}

TEST(Dictionary, IncludeIfPresentSkipsAMissingFile) {
  TempCase c;
  const auto file = c.write("d", "#includeIfPresent \"nothere\"\na 1;\n");
  EXPECT_EQ(Dictionary::read(file).keys(), vecOf({"a"}));
}

TEST(Dictionary, MacroScoping) {
  const Dictionary d = Dictionary::parse(
      "depth 0.5;\n"
      "a { b { c 7; } x 3; }\n"
      "top\n"
      "{\n"
      "    depth 2;\n"
      "    inner\n"
      "    {\n"
      "        outward $depth;\n"     // nearest enclosing: top/depth
      "        parent $..depth;\n"    // parent scope
      "        grand $...depth;\n"    // two levels up
      "        fromTop $:depth;\n"    // the top level
      "        deep $:a.b.c;\n"       // from the top, dotted
      "        braced ${depth};\n"    // ${name} form
      "        bracedTop ${:a.x};\n"  // ${:a.b}
      "    }\n"
      "    sub $:a.b.c;\n"
      "    here $.depth;\n"  // the current scope only
      "}\n"
      "local { q { r 4; } s $q.r; }\n"  // $a.b: sub-dictionary a of the current scope
      "origin (0 0 $depth);\n"          // one token in a list
      "points ((0 0 $depth) (1 1 $top.depth));\n");
  const Dictionary& inner = d.subDict("top").subDict("inner");
  EXPECT_DOUBLE_EQ(inner.getScalar("outward"), 2);
  EXPECT_DOUBLE_EQ(inner.getScalar("parent"), 2);
  EXPECT_DOUBLE_EQ(inner.getScalar("grand"), 0.5);
  EXPECT_DOUBLE_EQ(inner.getScalar("fromTop"), 0.5);
  EXPECT_DOUBLE_EQ(inner.getScalar("deep"), 7);
  EXPECT_DOUBLE_EQ(inner.getScalar("braced"), 2);
  EXPECT_DOUBLE_EQ(inner.getScalar("bracedTop"), 3);
  EXPECT_DOUBLE_EQ(d.subDict("top").getScalar("sub"), 7);
  EXPECT_DOUBLE_EQ(d.subDict("top").getScalar("here"), 2);
  EXPECT_DOUBLE_EQ(d.subDict("local").getScalar("s"), 4);
  EXPECT_EQ(d.getVector("origin"), Vec3(0, 0, 0.5));
  const auto p = d.getVectorList("points");
  EXPECT_EQ(p[1], Vec3(1, 1, 2));
  // The expanded token carries the line where the macro was used.
  EXPECT_EQ(d.getTokens("origin")[3].line, 20);
}

TEST(Dictionary, MacroMergesAndCopiesDictionaries) {
  const Dictionary d = Dictionary::parse(
      "base { p 1; q 2; nested { n 5; } }\n"
      "merged\n{\n    $base;\n    q 5;\n    r $p;\n}\n"
      "copy $base;\n"
      "later 1;\n"
      "later 2;\n"
      "useLater $later;\n"
      "list ( { $base; w 1; } { a $later; } );\n");
  const Dictionary& m = d.subDict("merged");
  EXPECT_EQ(m.keys(), vecOf({"p", "q", "nested", "r"}));
  EXPECT_EQ(m.getLabel("p"), 1);
  EXPECT_EQ(m.getLabel("q"), 5);
  EXPECT_EQ(m.getLabel("r"), 1);
  EXPECT_EQ(m.subDict("nested").name(), "<string>/merged/nested");
  EXPECT_TRUE(d.isDict("copy"));
  EXPECT_EQ(d.subDict("copy").getLabel("q"), 2);
  EXPECT_EQ(d.subDict("copy").name(), "<string>/copy");
  EXPECT_EQ(d.getLabel("useLater"), 2);
  const auto list = d.getDictList("list");
  EXPECT_EQ(list[0].getLabel("q"), 2);
  EXPECT_EQ(list[0].getLabel("w"), 1);
  EXPECT_EQ(list[1].getLabel("a"), 2);
}

TEST(Dictionary, MacroSourcesCountAsUsed) {
  Dictionary d = Dictionary::parse("depth 0.5;\nbase { p 1; }\nz $depth;\nm { $base; }\n");
  d.getScalar("z");
  const auto unused = d.unusedKeys();
  ASSERT_EQ(unused.size(), 1u);  // only m (never fetched); depth and base were used by macros
  EXPECT_EQ(unused[0], "<string>:4: key 'm' is not used");
}

TEST(Dictionary, UnusedKeysAreReportedRecursively) {
  TempCase c;
  const auto file = c.write("system/controlDict",
                            "endTime 1;\n"
                            "writeIntervall 0.1;\n"
                            "solver { tol 1e-6; maxIter 5; }\n"
                            "untouched { a 1; }\n"
                            "list ( { a 1; } );\n");
  const Dictionary d = Dictionary::read(file);
  d.getScalar("endTime");
  d.subDict("solver").getScalar("tol");
  d.getDictList("list");
  const auto unused = d.unusedKeys();
  const std::string f = file.string();
  ASSERT_EQ(unused.size(), 3u);
  EXPECT_EQ(unused[0], f + ":2: key 'writeIntervall' is not used");
  EXPECT_EQ(unused[1], f + ":3: key 'solver/maxIter' is not used");
  EXPECT_EQ(unused[2], f + ":4: key 'untouched' is not used");
  std::ostringstream os;
  d.warnUnused(os);
  EXPECT_EQ(os.str(), "Warning: " + unused[0] + "\nWarning: " + unused[1] + "\nWarning: " + unused[2] + "\n");
  // entry() looks without marking.
  EXPECT_NE(d.entry("writeIntervall"), nullptr);
  EXPECT_EQ(d.unusedKeys().size(), 3u);
}

TEST(Dictionary, SetCopyAndSetDict) {
  Dictionary d = Dictionary::parse("a 1;\n", "mem");
  d.set("b", "(1 2 3)");
  d.set("a", "2.5");
  d.set("c", "(0 0 $a)");
  d.set("s", "{ x 1; }");
  EXPECT_EQ(d.keys(), vecOf({"a", "b", "c", "s"}));
  EXPECT_DOUBLE_EQ(d.getScalar("a"), 2.5);
  EXPECT_EQ(d.getVector("b"), Vec3(1, 2, 3));
  EXPECT_EQ(d.getVector("c"), Vec3(0, 0, 2.5));
  EXPECT_EQ(d.subDict("s").name(), "mem/s");

  Dictionary sub;
  sub.set("type", "box");
  d.setDict("tank", sub);
  EXPECT_EQ(d.subDict("tank").getWord("type"), "box");
  EXPECT_EQ(d.subDict("tank").name(), "mem/tank");

  const Dictionary copy = d;  // deep copy: the original's marks do not change the copy
  Dictionary assigned;
  assigned = d;
  EXPECT_EQ(copy.subDict("s").getLabel("x"), 1);
  EXPECT_EQ(assigned.keys(), d.keys());
  EXPECT_NE(&copy.subDict("s"), &d.subDict("s"));
}

TEST(Dictionary, ErrorMethodNamesTheKeysLine) {
  const Dictionary d = Dictionary::parse("a 1;\nb 2;\n", "f");
  try {
    d.error("b", "b must be below 2");
    FAIL();
  } catch (const FatalIOError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_STREQ(e.what(), "f:2: key 'b': b must be below 2");
  }
}
