#pragma once
// Text for the XML files sphbasin writes (VTK .pvd, XDMF): numbers that read back exactly,
// and attribute or element text with XML's five special characters escaped.
#include <string>

namespace sph {
std::string numberText(double v);  // shortest text that reads back as the same double
std::string xmlEscape(const std::string& s);
}  // namespace sph
