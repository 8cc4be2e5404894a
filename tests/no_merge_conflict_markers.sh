#!/bin/sh
# Fails when a file of the source tree holds an unresolved merge conflict: a line that starts with
# seven '<' or seven '>' followed by a space or nothing (git's markers; a lone "=======" is also
# Markdown's heading underline, so it is not looked for). The build directories and .git are
# skipped. A file that names the pattern writes it as a regular expression, as this one does.
# Usage: no_merge_conflict_markers.sh SOURCE_DIR
set -u
root=$1
[ -d "$root" ] || { echo "no such directory: $root" >&2; exit 1; }
found=$(grep -rInE --exclude-dir='.git' --exclude-dir='build*' --exclude-dir='.cache' \
  '^(<{7}|>{7})( |$)' "$root")
status=$?
if [ "$status" -eq 0 ]; then
  echo "unresolved merge-conflict markers:" >&2
  printf '%s\n' "$found" | head -10 >&2
  exit 1
fi
[ "$status" -eq 1 ] || { echo "grep failed on $root" >&2; exit 1; }
exit 0
