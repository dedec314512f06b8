// A number as every CSV file Curio writes holds it: nine significant digits,
// enough to tell apart any two mutual informations a run can report.
#pragma once

#include <cstdio>
#include <string>

namespace curio {

inline std::string csv_number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

}  // namespace curio
