// The rules between the keys of a problem file, checked once every key has passed its own check
// (toml_walker.h): keys that say the same thing twice, keys that other settings make pointless,
// the model against the planform, and sizes that must come in order. Each names the keys and
// where they were given (file:line or --set). Internal to the reader.
#ifndef BOOMERANG_IO_PROBLEM_RULES_H_
#define BOOMERANG_IO_PROBLEM_RULES_H_

#include <optional>
#include <string>

#include "boomerang/io/problem_file.h"
#include "boomerang/io/toml_walker.h"
#include "boomerang/model/problem.h"

namespace boomerang::internal {

// Two given keys that describe the same thing (a measured mass and an areal density, the ZXZ
// attitude and the layover), or a parameter that attitude_zxz makes scattered without effect; on
// the given keys alone, before the ProblemFile is built.
std::optional<std::string> CheckConflicts(const TomlWalker& given);

// On the built file: the search box (CheckSearchBox, search_box_rules.h: a parameter that
// attitude_zxz makes free without effect), a given key that the other settings make pointless, a
// measured inertia given in part or not a rigid body's, the Hess polar's stall, the model against
// the shape and the handedness, the arms, averaged_global_stage, the family's steps, and the polar
// table's keys (the table itself is read afterwards, problem_file.cc).
std::optional<std::string> CheckModelRules(const TomlWalker& given, const ProblemFile& file);

// smaller < larger between two numbers of one unit (arm width and length, ...), on the built
// problem so that an ordering with a key the problem does not use is skipped: the default
// thickness cannot forbid a blade-element boomerang a 3 mm chord.
std::optional<std::string> CheckOrderings(const TomlWalker& given, const Problem& problem);

}  // namespace boomerang::internal

#endif  // BOOMERANG_IO_PROBLEM_RULES_H_
