// The keys that some settings of other keys make pointless (a polar's stall angle with the paper
// model, a fold angle for a shape that has none), each with the reason, in one ordered table.
// The reader refuses a file that gives one of them (problem_rules.cc: a file that gives a key
// expects it to matter), in this order; the key registry answers ProblemKey::WhyIneffective from
// it. Keys are the problem file's dotted keys, of any kind (numbers, choices, counts). Internal to
// the library.
#ifndef BOOMERANG_MODEL_INEFFECTIVE_KEYS_H_
#define BOOMERANG_MODEL_INEFFECTIVE_KEYS_H_

#include <optional>
#include <string_view>
#include <vector>

#include "boomerang/model/problem.h"

namespace boomerang::internal {

struct IneffectiveKey {
  std::string_view key;
  bool (*ineffective)(const Problem&);
  std::string_view reason;  // To follow "KEY has no effect".
};

// A key may have several rules; the reader reports the first that holds, in this order.
const std::vector<IneffectiveKey>& IneffectiveKeys();

// The reason of the first rule of the key that holds for this problem, or nullopt.
std::optional<std::string_view> WhyIneffective(std::string_view key, const Problem& problem);

}  // namespace boomerang::internal

#endif  // BOOMERANG_MODEL_INEFFECTIVE_KEYS_H_
