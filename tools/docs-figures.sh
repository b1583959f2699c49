#!/usr/bin/env bash
# Regenerates the figures docs/ quotes from the commands that produce them.
#
#   bash tools/docs-figures.sh           # rerun every block's command and rewrite the block
#   bash tools/docs-figures.sh --check   # only check that every block is well formed and names
#                                        # its command (the DocsFigures ctest runs this)
#   bash tools/docs-figures.sh [--check] docs/compression.md ...   # only the files named
#
# A generated block in a Markdown file is (each marker at the start of its line; a marker quoted
# inside a line, as in docs/architecture.md, is text)
#
#   <!-- figures: COMMAND -->
#   ...the command's standard output, verbatim...
#   <!-- /figures -->
#
# COMMAND runs with bash from the repository root, with SPECULA set to the built command line
# (build/release/specula unless SPECULA is already set). Each file is rewritten through a
# temporary file and renamed, so an interrupted run leaves every document whole.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=run
if [[ "${1:-}" == "--check" ]]; then
  mode=--check
  shift
fi
# The files named, else every Markdown file under docs/.
list_docs() {
  if (($# > 0)); then printf '%s\0' "$@"; else find docs -name '*.md' -print0 | sort -z; fi
}
export SPECULA=${SPECULA:-$PWD/build/release/specula}

status=0
blocks=0
while IFS= read -r -d '' doc; do
  grep -q '^<!-- figures:' "$doc" || continue
  # Well-formed: every opening names a command, and is closed before the next one opens.
  if ! awk -v doc="$doc" '
      /^<!-- figures:/ {
        if (open) { printf "%s:%d: a figures block opens inside another\n", doc, NR; bad = 1 }
        cmd = $0; sub(/.*<!-- figures:[ ]*/, "", cmd); sub(/[ ]*-->.*/, "", cmd)
        if (cmd == "") { printf "%s:%d: a figures block names no command\n", doc, NR; bad = 1 }
        open = NR; next }
      /^<!-- \/figures -->/ {
        if (!open) { printf "%s:%d: a figures block closes without opening\n", doc, NR; bad = 1 }
        open = 0 }
      END { if (open) { printf "%s:%d: a figures block is never closed\n", doc, open; bad = 1 }; exit bad }' "$doc"; then
    status=1
    continue
  fi
  blocks=$((blocks + $(grep -c '^<!-- figures:' "$doc")))
  [[ "$mode" == "--check" ]] && continue

  tmp=$(mktemp "$doc.XXXXXX")
  trap 'rm -f "$tmp"' EXIT INT TERM
  in_block=0
  while IFS= read -r line || [[ -n "$line" ]]; do
    if [[ "$line" =~ ^\<!--\ figures:\ *(.*[^ ])\ *--\> ]]; then
      command=${BASH_REMATCH[1]}
      printf '%s\n' "$line" >>"$tmp"
      echo "docs-figures: $doc: $command" >&2
      bash -c "$command" >>"$tmp"
      in_block=1
    elif [[ "$line" == "<!-- /figures -->"* ]]; then
      printf '%s\n' "$line" >>"$tmp"
      in_block=0
    elif ((in_block == 0)); then
      printf '%s\n' "$line" >>"$tmp"
    fi
  done <"$doc"
  mv "$tmp" "$doc"
  trap - EXIT INT TERM
done < <(list_docs "$@")

echo "docs-figures: $blocks generated block(s)" >&2
exit $status
