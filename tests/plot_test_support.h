// Reading back what the plot module produced: the data blocks of a gnuplot script, the series
// of a gnuplot SVG, the size of a PNG.
#ifndef BOOMERANG_TESTS_PLOT_TEST_SUPPORT_H_
#define BOOMERANG_TESTS_PLOT_TEST_SUPPORT_H_

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "plot/gnuplot_process.h"

namespace boomerang::testing {

// Skips the test when gnuplot cannot be run; the tests that need no gnuplot run regardless.
#define BOOMERANG_SKIP_WITHOUT_GNUPLOT()                                   \
  if (!boomerang::plot::FindExecutableOnPath("gnuplot")) {                 \
    GTEST_SKIP() << "gnuplot is not on PATH (Debian package gnuplot-nox)"; \
  }

// The rows of the inline data block $name of a gnuplot script; empty if there is none.
inline std::vector<std::vector<double>> DataBlock(const std::string& script,
                                                  const std::string& name) {
  std::vector<std::vector<double>> rows;
  const std::string start = "$" + name + " << EOD\n";
  size_t at = script.find(start);
  if (at == std::string::npos) return rows;
  std::istringstream in(script.substr(at + start.size()));
  std::string line;
  while (std::getline(in, line) && line != "EOD") {
    std::istringstream fields(line);
    std::vector<double> row;
    double value;
    while (fields >> value) row.push_back(value);
    rows.push_back(row);
  }
  return rows;
}

// How many data blocks the script defines.
inline int DataBlockCount(const std::string& script) {
  int count = 0;
  for (size_t at = script.find(" << EOD\n"); at != std::string::npos;
       at = script.find(" << EOD\n", at + 1)) {
    ++count;
  }
  return count;
}

// gnuplot's SVG puts each plotted series in <g id="gnuplot_plot_<N><panel>">, the panel letter
// a, b, c... in multiplot order (a series can be emitted twice, e.g. under an opaque key; it is
// counted once). Series per panel letter ('\0' for a single plot without a letter).
inline std::map<char, int> SeriesPerPanel(const std::string& svg) {
  std::map<char, std::set<std::string>> ids;
  // A plain scan rather than std::regex, whose inlined code trips GCC 12's
  // -Wmaybe-uninitialized under the sanitizer build's -O1.
  const std::string prefix = "<g id=\"gnuplot_plot_";
  for (size_t at = svg.find(prefix); at != std::string::npos; at = svg.find(prefix, at + 1)) {
    size_t end = at + prefix.size();
    const size_t digits_begin = end;
    while (end < svg.size() && svg[end] >= '0' && svg[end] <= '9') ++end;
    if (end == digits_begin) continue;
    const std::string number = svg.substr(digits_begin, end - digits_begin);
    char letter = '\0';
    if (end < svg.size() && svg[end] >= 'a' && svg[end] <= 'z') letter = svg[end++];
    if (end < svg.size() && svg[end] == '"') ids[letter].insert(number);
  }
  std::map<char, int> counts;
  for (const auto& [panel, set] : ids) counts[panel] = static_cast<int>(set.size());
  return counts;
}

// A whole SVG file: the XML declaration (or <svg) first and </svg> last.
inline bool IsWholeSvg(const std::string& text) {
  const size_t end = text.find_last_not_of(" \n\r\t");
  return (text.rfind("<?xml", 0) == 0 || text.rfind("<svg", 0) == 0) && end != std::string::npos &&
         end >= 5 && text.compare(end - 5, 6, "</svg>") == 0;
}

inline bool HasPngSignature(const std::string& bytes) {
  return bytes.size() > 24 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0 &&
         bytes.compare(12, 4, "IHDR") == 0;
}

// Width and height from the PNG's IHDR chunk (big-endian, bytes 16-23).
inline std::pair<std::uint32_t, std::uint32_t> PngSize(const std::string& bytes) {
  auto be32 = [&](size_t at) {
    std::uint32_t v = 0;
    for (size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  return {be32(16), be32(20)};
}

inline std::string FileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace boomerang::testing

#endif  // BOOMERANG_TESTS_PLOT_TEST_SUPPORT_H_
