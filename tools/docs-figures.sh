#!/usr/bin/env bash
# Regenerates the figures docs/ quotes from the commands that produce them.
#
#   bash tools/docs-figures.sh           # rerun every block's command and rewrite the block
#   bash tools/docs-figures.sh --check   # only check that every block is well formed and names
#                                        # its command (the DocsFigures ctest runs this)
#   bash tools/docs-figures.sh [--check] docs/compression.md ...   # only the files named
#   bash tools/docs-figures.sh --slow    # also rerun the blocks marked slow (minutes each)
#
# A generated block in a Markdown file is (each marker at the start of its line; a marker quoted
# inside a line, as in docs/architecture.md, is text)
#
#   <!-- figures: COMMAND -->
#   ...the command's standard output, verbatim...
#   <!-- /figures -->
#
# or `<!-- figures slow: COMMAND -->` for a command that takes many minutes (the 10,000-frame soak):
# without --slow such a block keeps the output it has.
#
# COMMAND runs with bash from the repository root, with SPECULA set to the built command line
# (build/release/specula unless SPECULA is already set). Each file is rewritten through a
# temporary file and renamed, so an interrupted run leaves every document whole.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=run
slow=0
if [[ "${1:-}" == "--check" ]]; then
  mode=--check
  shift
elif [[ "${1:-}" == "--slow" ]]; then
  slow=1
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
  grep -Eq '^<!-- figures( slow)?:' "$doc" || continue
  # Well-formed: every opening names a command, and is closed before the next one opens.
  if ! awk -v doc="$doc" '
      /^<!-- figures( slow)?:/ {
        if (open) { printf "%s:%d: a figures block opens inside another\n", doc, NR; bad = 1 }
        cmd = $0; sub(/.*<!-- figures( slow)?:[ ]*/, "", cmd); sub(/[ ]*-->.*/, "", cmd)
        if (cmd == "") { printf "%s:%d: a figures block names no command\n", doc, NR; bad = 1 }
        open = NR; next }
      /^<!-- \/figures -->/ {
        if (!open) { printf "%s:%d: a figures block closes without opening\n", doc, NR; bad = 1 }
        open = 0 }
      END { if (open) { printf "%s:%d: a figures block is never closed\n", doc, open; bad = 1 }; exit bad }' "$doc"; then
    status=1
    continue
  fi
  blocks=$((blocks + $(grep -Ec '^<!-- figures( slow)?:' "$doc")))
  [[ "$mode" == "--check" ]] && continue

  tmp=$(mktemp "$doc.XXXXXX")
  trap 'rm -f "$tmp"' EXIT INT TERM
  in_block=0
  while IFS= read -r line || [[ -n "$line" ]]; do
    if [[ "$line" =~ ^\<!--\ figures(\ slow)?:\ *(.*[^ ])\ *--\> ]]; then
      command=${BASH_REMATCH[2]}
      printf '%s\n' "$line" >>"$tmp"
      if [[ -n "${BASH_REMATCH[1]}" ]] && ((slow == 0)); then
        echo "docs-figures: $doc: kept (slow; --slow reruns it): $command" >&2
        in_block=2  # keep its lines
        continue
      fi
      echo "docs-figures: $doc: $command" >&2
      bash -c "$command" >>"$tmp"
      in_block=1
    elif [[ "$line" == "<!-- /figures -->"* ]]; then
      printf '%s\n' "$line" >>"$tmp"
      in_block=0
    elif ((in_block != 1)); then
      printf '%s\n' "$line" >>"$tmp"
    fi
  done <"$doc"
  mv "$tmp" "$doc"
  trap - EXIT INT TERM
done < <(list_docs "$@")

echo "docs-figures: $blocks generated block(s)" >&2
exit $status
