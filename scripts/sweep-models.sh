#!/usr/bin/env bash
# Loads and renders every model file under the given folders and prints one table row each:
# what `igstudio info` counts, how many warnings it gave, whether `igstudio render --model`
# drew it, and the first error. For trying igstudio on a folder of models nobody here wrote.
# usage: scripts/sweep-models.sh [-b BINARY] FOLDER...
#   -b BINARY   the igstudio to run (default: build/src/app/igstudio beside this script)
# Files are found by suffix: .ply .obj .stl .off .gltf .glb (any case). Each command gets
# 120 s (SWEEP_TIMEOUT to change it); a timeout shows as exit 124. Rendering needs no display.
# The exit status is 1 when any file crashed or timed out (exit status above 2), else 0: a
# file that fails with a message is a result, not a failure of the sweep.
set -uo pipefail

root="$(cd "$(dirname "$0")/.." && pwd)"
binary="$root/build/src/app/igstudio"
if [[ "${1:-}" == "-b" ]]; then
    binary="$2"
    shift 2
fi
if [[ $# -eq 0 ]]; then
    echo "usage: $0 [-b BINARY] FOLDER..." >&2
    exit 2
fi
if [[ ! -x "$binary" ]]; then
    echo "$0: no igstudio at $binary (build it, or give -b BINARY)" >&2
    exit 2
fi
limit="${SWEEP_TIMEOUT:-120}"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT

# The value of "KEY: value" in the info output, or "-".
field() {
    local value
    value="$(grep -m1 "^$1: " "$scratch/info.out" | cut -d' ' -f2-)"
    echo "${value:--}"
}

printf '| file | type | vertices | faces | triangles | load ms | warnings | info | render | first error or warning |\n'
printf '|---|---|---|---|---|---|---|---|---|---|\n'
status=0
while IFS= read -r -d '' file; do
    timeout "$limit" "$binary" info "$file" >"$scratch/info.out" 2>"$scratch/info.err"
    info=$?
    timeout "$limit" "$binary" render --model "$file" --keys 6 --size 320x240 \
        -o "$scratch/render.png" >/dev/null 2>"$scratch/render.err"
    render=$?
    if ((info > 2 || render > 2)); then
        status=1
    fi
    warnings="$(grep -c 'warning: ' "$scratch/info.err")"
    load="$(field load | cut -d' ' -f1)"
    # The first line that is not a warning, else the first warning; '|' would break the table.
    # (-m1 counts per file: both files' first lines would break the row in two.)
    message="$(grep -m1 -v 'warning: ' "$scratch/info.err" "$scratch/render.err" -h | head -n1)"
    [[ -n "$message" ]] || message="$(head -n1 "$scratch/info.err")"
    message="${message//|/\\|}"
    printf '| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n' "${file#./}" "$(field type)" \
        "$(field vertices)" "$(field faces)" "$(field triangles)" "$load" "$warnings" \
        "$([[ $info -eq 0 ]] && echo ok || echo "exit $info")" \
        "$([[ $render -eq 0 ]] && echo ok || echo "exit $render")" "${message:0:160}"
done < <(find "$@" -type f \( -iname '*.ply' -o -iname '*.obj' -o -iname '*.stl' -o \
    -iname '*.off' -o -iname '*.gltf' -o -iname '*.glb' \) -print0 | sort -z)
exit "$status"
