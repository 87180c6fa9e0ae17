#!/usr/bin/env bash
# scripts/replay-doc.sh DOC [WORKDIR]: replays the shell session a Markdown page shows, command by
# command, in a fresh copy of the source tree, and fails on the first command that fails.
#
# The session is every line starting with "$ " inside fenced blocks tagged ```sh (a line ending in
# "\" continues on the next). A command written "$ ! COMMAND" must fail: the page shows a refusal.
# The copy is WORKDIR/copy (default: a new temporary folder): the files git tracks and the new
# files it does not ignore (without git: the tree minus build*/), so a build in copy/build/release
# has the layout of build/release and the ccache launcher mostly hits. Each command runs from the
# copy's root in one bash session (cd and exports carry over) and its time is printed.
set -euo pipefail

if (($# < 1 || $# > 2)); then
  echo "usage: scripts/replay-doc.sh DOC [WORKDIR]" >&2
  exit 2
fi
doc=$(realpath "$1")
source_root=$(cd "$(dirname "$0")/.." && pwd)
work=${2:-$(mktemp -d)}
mkdir -p "$work"
work=$(realpath "$work")
copy=$work/copy
[[ -f $doc ]] || { echo "replay-doc: no such page: $1" >&2; exit 2; }

copy_tree() {
  rm -rf "$copy"
  mkdir -p "$copy"
  if git -C "$source_root" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    git -C "$source_root" ls-files -z --cached --others --exclude-standard |
      while IFS= read -r -d '' f; do [[ -e $source_root/$f ]] && printf '%s\0' "$f"; done |
      tar -C "$source_root" --null -T - -cf - | tar -C "$copy" -xf -
  else
    tar -C "$source_root" --exclude='./build*' -cf - . | tar -C "$copy" -xf -
  fi
}

# The page's commands as "LINE<TAB>COMMAND" records, NUL-separated.
commands() {
  awk '
    /^```sh[[:space:]]*$/ { block = 1; next }
    /^```/ { block = 0; next }
    !block { next }
    pending != "" { pending = pending "\n" $0; if ($0 !~ /\\$/) { printf "%s\t%s%c", start, pending, 0; pending = "" }; next }
    /^\$ / { start = NR; pending = substr($0, 3); if (pending !~ /\\$/) { printf "%s\t%s%c", start, pending, 0; pending = "" } }
  ' "$doc"
}

# One bash script of the whole session: each step echoed, timed, and checked.
session() {
  printf 'set -uo pipefail\ncd %q\n' "$copy"
  printf 'step_failed() { echo "replay-doc: %s:$1: exit $2: $3" >&2; exit 1; }\n' "$(basename "$doc")"
  local count=0 record line command expect_failure
  while IFS= read -r -d '' record; do
    line=${record%%$'\t'*}
    command=${record#*$'\t'}
    expect_failure=0
    if [[ $command == '! '* ]]; then expect_failure=1; command=${command#! }; fi
    printf 'printf "\\n$ %%s\\n" %q\n' "$command"
    printf 'SECONDS=0\n{\n%s\n}\nrc=$?\n' "$command"
    if ((expect_failure)); then
      printf '((rc != 0)) || step_failed %s 0 %q\n' "$line" "expected to fail: $command"
    else
      printf '((rc == 0)) || step_failed %s "$rc" %q\n' "$line" "$command"
    fi
    printf 'echo "[replay-doc: line %s, ${SECONDS} s]"\n' "$line"
    count=$((count + 1))
  done < <(commands)
  ((count > 0)) || { echo "replay-doc: $doc has no \$ commands in \`\`\`sh blocks" >&2; exit 2; }
}

script=$work/session.sh
session >"$script"
copy_tree
echo "replay-doc: $(basename "$doc") in $copy"
start=$(date +%s)
bash "$script"
echo "replay-doc: $(basename "$doc") replayed in $(($(date +%s) - start)) s"
