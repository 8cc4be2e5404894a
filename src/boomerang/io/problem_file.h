// Reading problem files: TOML text (docs/problem-files.md) plus "--set section.key=value"
// overrides, validated and converted into a Problem (SI units, radians) and, beside it, the
// settings the file gives for the library's entry points. Every key a file may contain is
// declared once, in the schema table (problem_schema.cc).
#ifndef BOOMERANG_IO_PROBLEM_FILE_H_
#define BOOMERANG_IO_PROBLEM_FILE_H_

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "boomerang/io/fit_spec.h"
#include "boomerang/model/problem.h"
#include "boomerang/options/dispersion_spec.h"
#include "boomerang/options/family_options.h"
#include "boomerang/options/optimizer_options.h"

namespace boomerang {

// Problem files are small text files; anything larger is refused unread.
inline constexpr std::size_t kMaxProblemFileBytes = std::size_t{1} << 20;

// What one problem file says: the question and, side by side, how to answer it. The settings
// are not part of the Problem (as Ceres keeps Solver::Options outside its Problem): each entry
// point takes the ones it reads, so that
//   Optimize(f.problem, f.optimizer, f.dispersion, f.family)
//   RunDispersion(f.problem, f.dispersion, options)
//   TraceReturnFamily(f.problem, f.family, f.dispersion)
// answer the file's question the way the command line does.
struct ProblemFile {
  Problem problem;             // Everything but the three sections below; name = the file's stem.
  OptimizerOptions optimizer;  // [optimize]'s solver keys (its constraints and bounds are the
                               // problem's optimization).
  DispersionSpec dispersion;   // [dispersion]: how throws scatter.
  // [family], with tolerance and num_threads from [optimize] (the file has no keys of its own
  // for them: a member returns when it comes back within optimize.tolerance).
  FamilyOptions family;
  FitSpec fit;       // [fit]: what `boomerang fit` estimates from which observed flights.
  std::string text;  // The file's text as read, for reports that show it.
};

// Reads a problem file, applies the overrides ("section.key=value", as from --set) on top of it,
// validates everything and fills *file. Keys the file leaves out take their defaults (those of
// a default-constructed Problem and settings), whatever *file held before. Returns false with
// one message in *error ("file:line: ..." or "--set KEY=VALUE: ...") on any problem, and then
// leaves *file untouched. Never throws for bad input; never prints. file and error must not be
// null.
bool LoadProblemFile(const std::filesystem::path& path, const std::vector<std::string>& overrides,
                     ProblemFile* file, std::string* error);

// The same from text; source_name is what messages call the file, and its stem is the name.
bool ParseProblemText(std::string_view toml_text, std::string_view source_name,
                      const std::vector<std::string>& overrides, ProblemFile* file,
                      std::string* error);

}  // namespace boomerang

#endif  // BOOMERANG_IO_PROBLEM_FILE_H_
