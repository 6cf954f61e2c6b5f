#!/usr/bin/env bash
# Regenerates docs/gallery: one picture per practical feature, each drawn by `igstudio render`
# from a --keys line, so every picture can be reproduced by hand with the line shown below.
# Usage: scripts/make-gallery.sh BINARY OUTDIR   (the models come from data/models)
set -euo pipefail

if [[ $# -ne 2 ]]; then
  echo "usage: $0 BINARY OUTDIR" >&2
  exit 2
fi
binary=$1
out=$2
here=$(cd "$(dirname "$0")/.." && pwd)
models=$here/data/models
size=640x480
mkdir -p "$out"

# picture NAME KEYS [STATE OPTIONS...]; with a model file the keys start from the look it opens
# in (object 6, Gouraud lit, light 1 off), and "" is no keys at all.
picture() {
  local name=$1 keys=$2
  shift 2
  "$binary" render --size "$size" "$@" ${keys:+--keys "$keys"} -o "$out/$name.png" >/dev/null
  echo "$out/$name.png"
}


picture first-render "" --model "$models/meshes/cow.ply"
picture p1-cube-chess "2 F2 Left Left Up"
picture p1-layers "2 p l Left Left Up"
picture p1-tetrahedron-lines "1 f l p"
picture p2-sphere-wireframe "5 l F4"
picture p2-cone-cylinder-lit "4 F3 Up Up"
picture p2-ply-beethoven "" --ply "$models/meshes/beethoven.ply"
picture p2-point-cloud "" --model "$models/clouds/frog_points.ply"
picture p2-obj-textured "F5 Up Left" --model "$models/formats/chess_cube.obj"
picture p2-revolved-pawn "l" --profile "$models/profiles/peon.ply" --sides 24
picture p3-crane "7 F4 q q q q q q s s s s z z z z Up"
picture p4-flat-shading "5 F3"
picture p4-gouraud-shading "5 F4"
picture p4-material "3 F4 m Up"
picture p4-phong "5 F8 m m"
picture p4-inspect-a-pixel "5 F8 k inspect:300,185"
picture p4-textured-board "8 F5 Up Up" --texture "$models/textures/chess.jpg"
picture p4-textured-sphere "5 F7" --texture "$models/textures/UV.jpg"
picture p4-vertex-colours "Up Left" --model "$models/formats/kd_cube.obj"
picture p4-transparent-background "5 F7" --no-axes --no-background --texture "$models/textures/UV.jpg"
picture p5-parallel-projection "2 v Left Up"
picture p5-array-pick "2 9 pick:320,240 Left"
picture p5-panned "pan:150,40" --model "$models/meshes/cow.ply"
picture viewer-help-overlay "7 F4 h"
picture views-face-normals "5 F3 n Up"
picture views-vertex-normals "2 F3 n n PgDown"
picture views-pick-buffer "b" --model "$models/meshes/rana.ply"
picture views-frames "7 F4 q q q q q q s s s s z z z z Up g"

# Your own shader: the examples of data/shaders (--shader starts in F8), and compare's heat maps
# of the wrong example and of the P4 exercise's two tries (compare exits 1 for them: they fail).
shaders=$here/data/shaders
picture shader-seed-phong "5" --shader "$shaders/seed_phong.frag"
picture shader-blinn-phong "5" --shader "$shaders/blinn_phong.frag"
picture shader-toon "" --model "$models/meshes/cow.ply" --shader "$shaders/toon.frag"
picture shader-normals "" --model "$models/meshes/beethoven.ply" --shader "$shaders/normals.frag"
picture shader-wrong-highlight "5" --shader "$shaders/wrong_highlight.frag"
heat_map() {
  local name=$1 shader=$2
  "$binary" compare --size "$size" --shader "$shader" --keys "5" -o "$out/$name.png" >/dev/null || true
  echo "$out/$name.png"
}
heat_map shader-compare-wrong-highlight "$shaders/wrong_highlight.frag"
heat_map shader-exercise-first-try "$shaders/exercise/1-diffuse-first-try.frag"
heat_map shader-exercise-diffuse-fixed "$shaders/exercise/2-diffuse-fixed.frag"

# A turntable of the working crane, as a looping GIF (igstudio record, encoded by ffmpeg).
if command -v ffmpeg >/dev/null; then
  "$binary" record --size 400x300 --seconds 4 --fps 10 --turntable --keys "7 a F4" \
    -o "$out/p3-crane-turntable.gif" >/dev/null
  echo "$out/p3-crane-turntable.gif"
fi

# The whole window (panel, status line), when a virtual X server and its tools are there. It
# starts with fresh settings, so nothing the user opened before shows up.
window_picture() {
  local config
  config=$(mktemp -d)
  XDG_CONFIG_HOME=$config xvfb-run -a -s "-screen 0 1180x800x24" bash -c '
    "$1" & app=$!
    for _ in $(seq 100); do
      window=$(xdotool search --onlyvisible --name "^igstudio$" 2>/dev/null | head -1)
      [[ -n $window ]] && break
      sleep 0.1
    done
    xdotool windowsize --sync "$window" 1180 800 windowmove --sync "$window" 0 0
    xdotool key --window "$window" 7 F4 q q q q s s s z z Up 2>/dev/null
    sleep 1
    import -window root "$2"
    kill $app' _ "$binary" "$out/viewer-window.png"
  rm -rf "$config"
  echo "$out/viewer-window.png"
}
if command -v xvfb-run >/dev/null && command -v xdotool >/dev/null && command -v import >/dev/null; then
  window_picture
fi
