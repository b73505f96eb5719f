#pragma once
// Time-folder names as OpenFOAM writes them: 0, 0.05, 0.1, 1.25 (general format with
// `precision` significant digits, no trailing zeros).
#include <string>

namespace sph {
std::string timeName(double t, int precision = 6);
}
