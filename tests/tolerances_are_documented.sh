#!/bin/sh
# Fails when an EXPECT_NEAR or ASSERT_NEAR of tests/*.cc holds a numeric literal (its bound, as a
# rule) with no comment on its lines or on the six lines above it, where the bound's derivation
# or its source is written (issue 31: no tolerance tuned by running the code once). A test whose
# heading comment derives the bounds of several assertions names it within reach of each.
# Usage: tolerances_are_documented.sh TESTS_DIR
set -u
dir=$1
[ -d "$dir" ] || { echo "no such directory: $dir" >&2; exit 1; }
found=$(awk '
  FNR == 1 { delete recent; n = 0; open = 0 }
  {
    line = $0
    if (!open && line ~ /(EXPECT|ASSERT)_NEAR\(/) { open = 1; text = ""; start = FNR; commented = 0
      for (k = 1; k <= 6; ++k) if (recent[(n - k + 7) % 7] ~ /\/\//) commented = 1 }
    if (open) { text = text " " line; if (line ~ /\/\//) commented = 1
      if (line ~ /;[[:space:]]*(\/\/.*)?$/) { open = 0
        if (!commented && text ~ /[0-9]\.[0-9]|[0-9]e-?[0-9]/) print FILENAME ":" start ": " substr(text, 1, 120) } }
    recent[n % 7] = line; n++
  }' "$dir"/*.cc)
if [ -n "$found" ]; then
  echo "tolerances without a derivation or a source in a comment beside them:" >&2
  printf '%s\n' "$found" >&2
  exit 1
fi
exit 0
