#!/usr/bin/env bash
# Renders a shot on a Slurm cluster: the frames split into ranges, one task
# of a job array per range (tween_cli, then render.py --frame-range), then a
# dependent job that checks every frame is there once and assembles the MP4.
#
#   slurm_render.sh [--chunk N] [--retries N] [--render "RENDER.PY OPTIONS"] [--sbatch "SBATCH OPTIONS"] [--wait]
#                   OUT.mp4 FRAMES POSE0 POSE1 [POSE...] [-- TWEEN_CLI OPTIONS...]
#
# Frames land in OUT's folder as <OUT's stem>.frames/frame_0000.png ...; the
# job scripts and logs in <OUT's stem>.farm/. Running the same command again
# renders only the frames that are missing. tween_cli and blender are found
# on PATH, or given by TWEEN_CLI and BLENDER (RENDER_PY: render.py). The shot
# folder must be on storage that every node sees.
#
#   --chunk N      frames per task (default 25)
#   --retries N    attempts after a failure, within the task (default 2)
#   --render "..." options for render.py (--engine, --resolution, --samples, --camera ...)
#   --sbatch "..." options for both sbatch calls (--partition, --time, --account ...)
#   --wait         wait for the shot: exit 0 only when the MP4 was made
set -euo pipefail
me="$(basename "$0")"
die() { echo "$me: $*" >&2; exit 2; }

chunk=25 retries=2 render_opts="" sbatch_opts="" wait=0
while [ $# -gt 0 ]; do
  case "$1" in
    --chunk) chunk="${2:?}"; shift 2 ;;
    --retries) retries="${2:?}"; shift 2 ;;
    --render) render_opts="${2?}"; shift 2 ;;
    --sbatch) sbatch_opts="${2?}"; shift 2 ;;
    --wait) wait=1; shift ;;
    -h|--help) sed -n '2,21p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --) break ;;
    -*) die "unknown option '$1' (see --help)" ;;
    *) break ;;
  esac
done
[ $# -ge 4 ] || die "usage: $me [options] OUT.mp4 FRAMES POSE0 POSE1 [POSE...] [-- TWEEN_CLI OPTIONS...]"
out="$1" frames="$2"; shift 2
poses=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do poses+=("$1"); shift; done
[ "${1:-}" = "--" ] && shift
tween_opts=("$@")
[[ "$out" == *.mp4 ]] || die "$out: the output must end in .mp4"
[[ "$frames" =~ ^[0-9]+$ ]] && [ "$frames" -ge 2 ] || die "FRAMES: '$frames' is not a number >= 2"
[[ "$chunk" =~ ^[0-9]+$ ]] && [ "$chunk" -ge 1 ] || die "--chunk: '$chunk' is not a number >= 1"
[[ "$retries" =~ ^[0-9]+$ ]] || die "--retries: '$retries' is not a number >= 0"
[ ${#poses[@]} -ge 2 ] || die "give at least two poses"
for p in "${poses[@]}"; do [ -f "$p" ] || { echo "$me: $p: no such file" >&2; exit 1; }; done

# Absolute paths everywhere: sbatch runs a copy of each script from its spool folder.
abs() { (cd "$(dirname "$1")" && printf '%s/%s' "$(pwd -P)" "$(basename "$1")"); }
tool() { local t; t="$(command -v "$1")" || { echo "$me: '$1' not found (set $2)" >&2; exit 1; }; abs "$t"; }
tween="$(tool "${TWEEN_CLI:-tween_cli}" TWEEN_CLI)"
blender="$(tool "${BLENDER:-blender}" BLENDER)"
here="$(cd "$(dirname "$0")" && pwd -P)"
render_py="$(abs "${RENDER_PY:-$here/../blender/render.py}")"
[ -f "$render_py" ] || { echo "$me: $render_py: no such file (set RENDER_PY)" >&2; exit 1; }
for t in sbatch scontrol; do command -v "$t" >/dev/null || { echo "$me: '$t' not found: is this a Slurm submit host?" >&2; exit 1; }; done
mkdir -p "$(dirname "$out")"
out="$(abs "$out")"
abs_poses=()
for p in "${poses[@]}"; do abs_poses+=("$(abs "$p")"); done
stem="$(basename "$out" .mp4)"
frames_dir="$(dirname "$out")/$stem.frames"
farm="$(dirname "$out")/$stem.farm"
mkdir -p "$frames_dir" "$farm"
fps=24
for ((i = 0; i < ${#tween_opts[@]}; i++)); do [ "${tween_opts[$i]}" = "--fps" ] && fps="${tween_opts[$((i + 1))]:-24}"; done
digits=4; [ ${#frames} -gt 4 ] && [ $((frames - 1)) -ge 10000 ] && digits=${#frames}

# Work left from a cancelled or killed run goes; whole frames stay.
rm -rf "$farm"/work.* "$frames_dir"/.render-*

# The ranges still to render: runs of missing frames, cut into chunks.
: > "$farm/ranges.txt"
a=-1
for ((k = 0; k <= frames; k++)); do
  if [ "$k" -lt "$frames" ] && [ ! -f "$(printf "%s/frame_%0${digits}d.png" "$frames_dir" "$k")" ]; then
    [ "$a" -lt 0 ] && a=$k
    if [ $((k - a + 1)) -eq "$chunk" ]; then echo "$a $k" >> "$farm/ranges.txt"; a=-1; fi
  elif [ "$a" -ge 0 ]; then
    echo "$a $((k - 1))" >> "$farm/ranges.txt"; a=-1
  fi
done
tasks="$(wc -l < "$farm/ranges.txt")"

q() { [ $# -eq 0 ] || printf '%q ' "$@"; }   # words for a command line (none: nothing)
q1() { printf '%q' "$1"; }   # one word inside a longer one
cat > "$farm/task.sh" <<EOF
#!/usr/bin/env bash
# One range of frames: tween_cli's animation rendered over the range (the
# whole motion, so that every task frames it with the same camera), the
# frames moved into place whole.
# Written by $me; runs from Slurm's spool folder, so every path is absolute.
set -uo pipefail
read -r a b < <(sed -n "\$((SLURM_ARRAY_TASK_ID + 1))p" $(q "$farm/ranges.txt"))
work="\$(mktemp -d $(q1 "$farm")/work.\${SLURM_ARRAY_JOB_ID:-0}.\${SLURM_ARRAY_TASK_ID}.XXXXXX)"
child=0
stop() {  # scancel / pre-emption: the child stops at its next frame; nothing half-written stays
  [ "\$child" -gt 0 ] && kill -TERM "\$child" 2>/dev/null && wait "\$child"
  rm -rf "\$work"
  echo "task \$SLURM_ARRAY_TASK_ID (frames \$a:\$b): interrupted" >&2
  exit 143
}
trap stop TERM INT
run() { "\$@" & child=\$!; wait "\$child"; local rc=\$?; child=0; return "\$rc"; }
for attempt in \$(seq 0 $retries); do
  rm -rf "\$work/anim.glb" "\$work/frames"
  if run $(q "$tween" "${abs_poses[@]}") -n $frames -o "\$work/anim.glb" -q $(q "${tween_opts[@]}") &&
     run $(q "$blender") -b --factory-startup --python-exit-code 1 -P $(q "$render_py") -- "\$work/anim.glb" \\
         "\$work/frames/frame_####.png" --frame-range "\$a:\$b" $render_opts; then
    ok=1
    for k in \$(seq "\$a" "\$b"); do [ -f "\$(printf "%s/frames/frame_%04d.png" "\$work" "\$k")" ] || ok=0; done
    if [ "\$ok" -eq 1 ]; then
      for k in \$(seq "\$a" "\$b"); do
        mv -f "\$(printf "%s/frames/frame_%04d.png" "\$work" "\$k")" "\$(printf "%s/frame_%0${digits}d.png" $(q "$frames_dir") "\$k")"
      done
      rm -rf "\$work"
      echo "task \$SLURM_ARRAY_TASK_ID: frames \$a:\$b rendered (attempt \$((attempt + 1)))"
      exit 0
    fi
    echo "task \$SLURM_ARRAY_TASK_ID: frames \$a:\$b: render.py left frames missing" >&2
  fi
  echo "task \$SLURM_ARRAY_TASK_ID: frames \$a:\$b: attempt \$((attempt + 1)) of $((retries + 1)) failed" >&2
done
rm -rf "\$work"
exit 1
EOF

cat > "$farm/assemble.sh" <<EOF
#!/usr/bin/env bash
# Every frame there exactly once, or the missing ranges; then the MP4.
# Written by $me.
set -uo pipefail
frames_dir=$(q "$frames_dir")
missing="" count=0 a=-1
for ((k = 0; k <= $frames; k++)); do
  if [ "\$k" -lt $frames ] && [ ! -s "\$(printf "%s/frame_%0${digits}d.png" "\$frames_dir" "\$k")" ]; then
    [ "\$a" -lt 0 ] && a=\$k
    count=\$((count + 1))
  elif [ "\$a" -ge 0 ]; then
    missing="\$missing\${missing:+, }\$a:\$((k - 1))"; a=-1
  fi
done
extra="\$(cd "\$frames_dir" && ls -A | grep -Ev '^frame_[0-9]{$digits}\.png\$' | head -5)"
echo "\$missing" > $(q "$farm/missing.txt")
if [ -n "\$missing" ]; then
  echo "assemble: \$count of $frames frames missing: \$missing (rerun the same command to render them)" >&2
  exit 1
fi
[ -z "\$extra" ] || { echo "assemble: files that are not frames in \$frames_dir: \$extra" >&2; exit 1; }
tmp=$(q1 "$(dirname "$out")")/.$(q1 "$stem").assemble.\$\$.mp4
trap 'rm -f "\$tmp"' EXIT
ffmpeg -v error -y -framerate $fps -i "\$frames_dir/frame_%0${digits}d.png" -vf "scale=trunc(iw/2)*2:trunc(ih/2)*2" \\
  -c:v libx264 -pix_fmt yuv420p -f mp4 "\$tmp" || { echo "assemble: ffmpeg failed" >&2; exit 1; }
n="\$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "\$tmp")"
[ "\$n" = "$frames" ] || { echo "assemble: the movie has \$n frames, not $frames" >&2; exit 1; }
mv -f "\$tmp" $(q "$out")
echo "assemble: $out, $frames frames at $fps fps"
EOF
chmod +x "$farm/task.sh" "$farm/assemble.sh"
rm -f "$out" "$farm/missing.txt"

# shellcheck disable=SC2086  # sbatch_opts: options as the user wrote them
deps=()
if [ "$tasks" -gt 0 ]; then
  array="$(sbatch --parsable --job-name="$stem.render" --array=0-$((tasks - 1)) --output="$farm/task_%A_%a.log" \
           $sbatch_opts "$farm/task.sh")"
  array="${array%%;*}"
  deps=(--dependency="afterany:$array")
  echo "$me: job array $array: $tasks tasks of up to $chunk frames"
else
  echo "$me: every frame is rendered already"
fi
# shellcheck disable=SC2086
assemble="$(sbatch --parsable --job-name="$stem.assemble" "${deps[@]}" --output="$farm/assemble_%j.log" \
            $sbatch_opts "$farm/assemble.sh")"
assemble="${assemble%%;*}"
echo "$me: assemble job $assemble -> $out"
[ "$wait" -eq 1 ] || exit 0

state=""
while :; do
  state="$(scontrol show job "$assemble" -o 2>/dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2 || true)"
  case "$state" in
    COMPLETED|FAILED|CANCELLED|TIMEOUT|NODE_FAIL|PREEMPTED|OUT_OF_MEMORY|DEADLINE|BOOT_FAIL) break ;;
    "") [ -f "$out" ] && state=COMPLETED && break ;;
  esac
  sleep 2
done
if [ "$state" = COMPLETED ] && [ -f "$out" ]; then
  echo "$me: done: $out"
  exit 0
fi
missing="$(cat "$farm/missing.txt" 2>/dev/null || true)"
echo "$me: the shot failed ($state)${missing:+: frames $missing are missing}; logs in $farm" >&2
exit 1
