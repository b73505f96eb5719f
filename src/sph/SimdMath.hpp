#pragma once
// Square root for `omp simd` loops. GCC does not vectorise std::sqrt while -fmath-errno is on
// (the default; the build does not change it), so the hot loop takes r = x / sqrt(x) from a
// bit-trick start and Newton steps (quadratic: 3 steps reach float, 4 double round-off,
// a few ulp). x = 0 gives 0. Plain arithmetic only, so it vectorises.
#include <bit>
#include <cmath>
#include <cstdint>
#include <type_traits>

namespace sph {

template <class T>
inline T simdSqrt(T x) {
  static_assert(std::is_floating_point_v<T>);
#if defined(__NO_MATH_ERRNO__)
  return std::sqrt(x);  // vectorises (BuiltSchemes.cpp is built with -fno-math-errno)
#endif
  if constexpr (std::is_same_v<T, float>) {
    const float xs = x + 1e-30f;
    float y = std::bit_cast<float>(std::int32_t(0x5f375a86) - (std::bit_cast<std::int32_t>(xs) >> 1));
    const float hx = 0.5f * xs;
    y = y * (1.5f - hx * y * y);
    y = y * (1.5f - hx * y * y);
    y = y * (1.5f - hx * y * y);
    return x * y;
  } else {
    const double xs = x + 1e-300;
    double y =
        std::bit_cast<double>(std::int64_t(0x5fe6eb50c7b537a9) - (std::bit_cast<std::int64_t>(xs) >> 1));
    const double hx = 0.5 * xs;
    y = y * (1.5 - hx * y * y);
    y = y * (1.5 - hx * y * y);
    y = y * (1.5 - hx * y * y);
    y = y * (1.5 - hx * y * y);
    return x * y;
  }
}

}  // namespace sph
