#include "core/Registry.hpp"

#include <gtest/gtest.h>

using namespace sph;

namespace {
struct Shape {
  using Selector = Registry<Shape, double>;
  virtual ~Shape() = default;
  virtual double area() const = 0;
};
struct Square : Shape {
  explicit Square(double a) : a_(a) {}
  double area() const override { return a_ * a_; }
  double a_;
};
SPH_REGISTER(Shape, Square, "square");
}  // namespace

TEST(Registry, CreatesRegisteredAndListsValidOnUnknown) {
  auto s = Shape::Selector::instance().create("square", "shape", 3.0);
  EXPECT_DOUBLE_EQ(s->area(), 9.0);
  try {
    Shape::Selector::instance().create("circle", "shape", 1.0);
    FAIL() << "expected an error";
  } catch (const FatalError& e) {
    EXPECT_NE(std::string(e.what()).find("Unknown shape 'circle'; valid: square"), std::string::npos);
  }
}
