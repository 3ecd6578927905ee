// A time in a message: 9 significant digits ("1e-07", "0.055016"), where
// std::to_string's fixed six decimals print every t below 1e-6 as 0.000000.
#pragma once

#include <cstdio>
#include <string>

namespace mmale {

inline std::string time_text(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", t);
  return text;
}

}  // namespace mmale
