// Run-time selection of function objects (DESIGN §9): the registry holds the models of the
// shared library, and an unknown type is an error at its line listing them.
#include <gtest/gtest.h>

#include "../core/TempCase.hpp"
#include "functionObjects/FunctionObject.hpp"

using namespace sph;

TEST(FunctionObjectSelection, RegisteredNamesIncludeProbesAndSurfaceElevation) {
  const auto names = FunctionObject::Selector::instance().names();
  for (const char* n : {"probes", "surfaceElevation"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
}

TEST(FunctionObjectSelection, UnknownTypeListsRegisteredNames) {
  sph::test::TempCase tc;
  const Dictionary control =
      Dictionary::parse("functions\n{\n    gauges\n    {\n        type  surfaceElevations;\n    }\n}\n",
                        "case/system/controlDict");
  // Aggregate initialisation (assigning the name triggers a false g++ 12 -Wrestrict warning).
  const FunctionObjectContext ctx{tc.dir(), "0", 1000, 0, 7, 0.01, 3};
  try {
    FunctionObject::readAll(control, ctx);
    FAIL() << "expected an error";
  } catch (const FatalIOError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), "case/system/controlDict");
    EXPECT_EQ(e.line(), 5);
    EXPECT_NE(what.find("Unknown function object 'surfaceElevations'; valid: "), std::string::npos) << what;
    const std::string valid = what.substr(what.find("valid: "));
    EXPECT_NE(valid.find("probes"), std::string::npos) << what;
    EXPECT_NE(valid.find("surfaceElevation"), std::string::npos) << what;
  }
  EXPECT_FALSE(std::filesystem::exists(tc.dir() / "postProcessing"));
}
