#include "boomerang/io/problem_messages.h"

#include <fmt/format.h>

#include <cstddef>

#include "boomerang/core/spelling_suggestion.h"

namespace boomerang::internal {

std::string Join(const std::vector<std::string_view>& items, std::string_view quote) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) {
      out += ", ";
    }
    out += quote;
    out += items[i];
    out += quote;
  }
  return items.empty() ? std::string("(none)") : out;
}

std::string UnknownSectionMessage(std::string_view path) {
  const std::vector<std::string_view> sections = SectionNames();
  std::string message = fmt::format("unknown section [{}]; valid sections: {}",
                                    ShortenedForMessage(path), Join(sections));
  if (auto suggestion = Closest(path, sections)) {
    message += fmt::format("; did you mean [{}]?", *suggestion);
  }
  return message;
}

std::string UnknownKeyMessage(std::string_view section, std::string_view name) {
  const std::vector<std::string_view> keys = KeyNames(section);
  std::string message =
      section.empty()
          ? fmt::format("unknown top-level key '{}'; valid top-level keys: {}; sections: {}",
                        ShortenedForMessage(name), Join(keys), Join(SectionNames()))
          : fmt::format("unknown key '{}.{}' in [{}]; valid keys: {}", ShortenedForMessage(section),
                        ShortenedForMessage(name), ShortenedForMessage(section), Join(keys));
  if (auto suggestion = Closest(name, keys)) {
    return message + fmt::format("; did you mean '{}'?", *suggestion);
  }
  // The right key in the wrong section is a common slip, e.g. gravity under [throw].
  std::size_t best_distance = kMaxTypoDistance + 1;
  std::string best;
  for (const KeySpec& spec : Schema()) {
    if (spec.section == section) {
      continue;
    }
    if (best_distance == 0) break;  // The same name: nothing comes nearer.
    // Only a distance below the best so far matters; the band makes a huge name cheap.
    const std::size_t distance = BoundedEditDistance(name, spec.name, best_distance - 1);
    if (distance < best_distance) {
      best = FullKey(spec);
      best_distance = distance;
    }
  }
  if (!best.empty()) {
    message += fmt::format("; did you mean '{}'?", best);
  }
  return message;
}

std::string_view TypeName(toml::node_type type) {
  switch (type) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a floating-point number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

std::string VectorRangeText(const KeySpec& spec) {
  if (spec.ranges[0] == spec.ranges[1] && spec.ranges[0] == spec.ranges[2]) {
    return "each in " + RangeText(spec.ranges[0], "");
  }
  std::string text;
  for (std::size_t i = 0; i < 3; ++i) {
    text += fmt::format("{}{} in {}", i > 0 ? ", " : "", spec.element_names[i],
                        RangeText(spec.ranges[i], ""));
  }
  return text;
}

std::string ChoicesText(const KeySpec& spec) { return Join(spec.choices, "\""); }

std::string SyntaxErrorMessage(std::string_view source_name, const toml::parse_error& e) {
  // toml++ quotes the key it stumbled on, which may be as long as the file.
  std::string message =
      fmt::format("{}:{}:{}: {}", source_name, e.source().begin.line, e.source().begin.column,
                  ShortenedForMessage(e.description(), 4 * kMaxQuotedCharacters));
  // toml++ words a repeated key as a redefinition; say plainly what the user did.
  if (e.description().find("cannot redefine existing table") != std::string_view::npos) {
    message += " (repeated table: each table may be defined only once)";
  } else if (e.description().find("cannot redefine existing") != std::string_view::npos) {
    message += " (repeated key: each key may be given only once)";
  }
  return message;
}

}  // namespace boomerang::internal
