#!/usr/bin/env bash
# docs/analysis.md holds the option listing of `sandpile-analyze all --help` between its
# begin/end markers: fails, showing the difference, when the two disagree.
#   docs_options.sh SANDPILE_ANALYZE DOCS_ANALYSIS_MD
set -euo pipefail
analyze=$1 doc=$2
diff -u --label "$doc" --label "$analyze all --help" \
  <(sed -n '/^<!-- begin: the options of sandpile-analyze all --help -->$/,/^<!-- end: the options -->$/p' "$doc" | sed '1,2d;$d' | sed '$d') \
  <("$analyze" all --help | sed -n '/^Input:$/,$p')
