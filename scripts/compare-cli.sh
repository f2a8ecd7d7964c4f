#!/bin/bash
# Runs the same jobs through two tween_cli builds (say, main before and after a
# refactor) and compares exit codes, messages, the JSON report (timings
# masked) and every output file byte for byte. Needs assimp-testmodels and
# python3-numpy/scipy for the engine cases.
#   scripts/compare-cli.sh OLD_TWEEN_CLI NEW_TWEEN_CLI
OLD=$(realpath "${1:?usage: compare-cli.sh OLD_TWEEN_CLI NEW_TWEEN_CLI}")
NEW=$(realpath "${2:?usage: compare-cli.sh OLD_TWEEN_CLI NEW_TWEEN_CLI}")
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
W="$(mktemp -d)"; trap 'rm -rf "$W"' EXIT
D=$ROOT/examples/data
S=$D/cube_start.obj; E=$D/cube_end.obj
cp /usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb "$W/eng_s.glb"
/usr/bin/python3 "$ROOT/examples/demos/make_exploded_engine.py" "$W/eng_s.glb" "$W/eng_e.glb"
fails=0; n=0
run() {
  n=$((n+1))
  for w in old new; do
    rm -rf $W/$w; mkdir -p $W/$w; cd $W/$w
    exe=$OLD; [ $w = new ] && exe=$NEW
    "$exe" "$@" > stdout 2> stderr; echo $? > rc
    sed -i 's/"\(read\|plan\|write\)": [0-9.e-]*/"\1": T/' stdout
    sed -i "s#$W/$w#W#g" stdout stderr
  done
  if ! diff -r $W/old $W/new > $W/diff.txt; then fails=$((fails+1)); echo "DIFF: $*"; head -20 $W/diff.txt; fi
}
run $S $E -n 12 -o f/f%03d.obj
run $S $E -n 12 -o f/f%03d.ply --ease in-out
run $S $E -n 12 -o f/f%03d.stl --motion screw
run $S $E -n 12 -o f/f%03d.off --pivot origin --precision 9
run $S $E -n 12 -o a.glb --fps 30 --json
run $S $E -n 12 -o a.gltf --json -q
run $S $E $S -n 25 -o f/f%02d.obj --interp smooth --key-frames 0,10,24 --json --turns 1,0
run $S $E $S -n 25 -o f/f%02d.glb --frame-range 3:7 --start-number 100
run $S $E -n 12 -o f/f%03d.obj --ease cubic-bezier:0.1,0.2,0.3,1.5 --json
run $S $E -n 1 -o f/f%03d.obj --json
run $S $E -n 5 -o f/f%03d.obj --ease bogus
run $S $E -n 5 -o f/f%03d.obj --key-frames 0,5
run $S $E -n 5 -o f/f%03d.obj --key-frames 0,3,2
run $S $E -n 5 -o f/f%03d.obj --frame-range 3:9 --json
run $S $E -n 5 -o f/f%03d.obj --frame-range x
run $S $E -n 5 -o f/f%03d.obj --turns 1,2
run $S $E -n 5 -o f/f%03d.obj --pivot 1,2
run $S $E -n 5 -o f/f.obj
run $S $E -n 5 -o f/f%03d.obj --interp smooth --motion screw
run $S /nonexistent.obj -n 5 -o f/f%03d.obj --json
run $S $E -n 5 -o $S
run $S $E -n 5 -o f/f%03d.obj --tolerance 1e-9 --json
run $S $E -n 5 -o f/f%03d.obj --match geometry --json
run $S $E -n 5 -o f/f%03d.obj --parts components --json
run $S $E -n 5 -o f/f%03d.obj --parts whole --match-parts nearest --json
G=$W
run $G/eng_s.glb $G/eng_e.glb -n 12 -o x.glb --json
run $G/eng_s.glb $G/eng_e.glb -n 12 -o f/f%02d.obj --json
run $G/eng_s.glb $G/eng_e.glb -n 12 -o f/f%02d.ply --match-parts nearest --json
run $G/eng_s.glb $G/eng_e.glb -n 12 -o f/f%02d.ply --match-parts order --parts whole --json
run $G/eng_s.glb $G/eng_e.glb $G/eng_s.glb -n 12 -o x.gltf --interp smooth --ease in --json
echo "compare-cli.sh: $n cases, $fails differ"
[ "$fails" -eq 0 ]
