#include "plot/gnuplot_script.h"

#include <fmt/format.h>

#include <array>
#include <cmath>

namespace boomerang::plot {

std::string GnuplotQuoted(std::string_view text) {
  std::string quoted = "'";
  for (const char c : text) {
    if (c == '\'') {
      quoted += "''";
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      quoted += ' ';
    } else {
      quoted += c;
    }
  }
  quoted += '\'';
  return quoted;
}

std::string GnuplotNumber(double value) {
  // gnuplot reads "nan" and "inf" as missing points; say so explicitly.
  if (!std::isfinite(value)) return "NaN";
  return fmt::format("{:.7g}", value);
}

std::string GnuplotDataBlock(std::string_view name, const std::vector<std::vector<double>>& rows) {
  std::string block = fmt::format("${} << EOD\n", name);
  for (const std::vector<double>& row : rows) {
    for (size_t i = 0; i < row.size(); ++i) {
      if (i > 0) block += ' ';
      block += GnuplotNumber(row[i]);
    }
    block += '\n';
  }
  block += "EOD\n";
  return block;
}

std::string_view CurveColour(size_t index) {
  static constexpr std::array<std::string_view, 8> kColours = {
      "#0000ff", "#00a000", "#e00000", "#00b4c8", "#ff8c00", "#8000c0", "#804000", "#ff00ff"};
  return kColours[index % kColours.size()];
}

}  // namespace boomerang::plot
