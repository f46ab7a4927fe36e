#!/usr/bin/env bash
# The map corpus: every map of tests/data/maps, the team and each vehicle alone, with and without
# --airspace-free; MovingAI maps at 0.1, 0.2 and 0.3 m per character, ROS maps as they are. The
# time limit is 120 s plus 1 s per 5 square metres of the map (the UGV's laser sweeps about
# 10 m^2/s; --m2-per-s), at most 1200 s (--max-time). Writes DIR/runs/NAME/ per run and
# DIR/corpus.tsv (one row per run); prints the table as Markdown.
#
#   scripts/corpus.sh [--bin build/coexplore] [--config configs/paper.yaml] [--out out/corpus] [--jobs N] [--quick]
#                     [--max-time S] [--m2-per-s A] [--modes "collab ugv uav"] [--resolutions "0.1 0.2 0.3"]
#                     [--no-airspace-free] [--ros-only] [--check]
# --quick: the ROS maps and two MovingAI maps at 0.2 m, team and UGV alone, no --airspace-free.
# --max-time: the cap of the time limit (1200 s); --m2-per-s: the square metres of map per second
# of the time limit beyond its 120 s (5; the UAV's camera sweeps about 1.5 m^2/s: 1 gives the UAV
# alone time to finish); --modes: which runs (all three); --no-airspace-free: only the runs without it;
# --ros-only: only the ROS maps (the SLAM-built and simulator maps of tests/data/maps/ros).
# --check: exit 1 when a run collides or fails (make test runs --quick --check).
# --config: the parameters of every run (configs/paper.yaml).
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/coexplore config=configs/paper.yaml out=out/corpus jobs=$(nproc) quick=0 check=0 max_time=1200 m2_per_s=5 mode_list="collab ugv uav" resolutions="0.1 0.2 0.3" both_air=1 ros_only=0
while [ $# -gt 0 ]; do
  case "$1" in
    --bin) bin=$2; shift 2 ;;
    --config) config=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --quick) quick=1; shift ;;
    --max-time) max_time=$2; shift 2 ;;
    --m2-per-s) m2_per_s=$2; shift 2 ;;
    --modes) mode_list=$2; shift 2 ;;
    --resolutions) resolutions=$2; shift 2 ;;
    --no-airspace-free) both_air=0; shift ;;
    --ros-only) ros_only=1; shift ;;
    --check) check=1; shift ;;
    *) echo "corpus: unknown option $1" >&2; exit 2 ;;
  esac
done
[[ "$m2_per_s" =~ ^[0-9]+([.][0-9]+)?$ ]] && awk "BEGIN { exit !($m2_per_s > 0) }" || { echo "corpus: --m2-per-s must be a positive number" >&2; exit 2; }
for m in $mode_list; do case "$m" in collab|ugv|uav) ;; *) echo "corpus: --modes: '$m' is not collab, ugv or uav" >&2; exit 2 ;; esac; done
command -v jq > /dev/null || { echo "corpus: needs jq (scripts/setup.sh installs it)" >&2; exit 2; }
[ -x "$bin" ] || { echo "corpus: $bin: no such program" >&2; exit 2; }
[ -f "$config" ] || { echo "corpus: $config: no such file" >&2; exit 2; }
rm -rf "$out" && mkdir -p "$out/runs"

# Lines "name<TAB>map options<TAB>mode<TAB>airspace flag".
cases() {
  local modes air=("" --airspace-free) res movingai
  read -r -a modes <<< "$mode_list"
  read -r -a res <<< "$resolutions"
  [ "$both_air" = 1 ] || air=("")
  movingai=$(ls tests/data/maps/movingai/*.map)
  if [ "$quick" = 1 ]; then modes=(collab ugv) air=("") res=(0.2); movingai="tests/data/maps/movingai/room-64-64-8.map tests/data/maps/movingai/random-64-64-10.map"; fi
  [ "$ros_only" = 0 ] || movingai=""
  for m in tests/data/maps/ros/*/*.yaml; do
    for mode in "${modes[@]}"; do for a in "${air[@]}"; do
      printf '%s\t%s\t%s\t%s\n' "$(basename "$(dirname "$m")")" "--map $m" "$mode" "$a"
    done; done
  done
  for m in $movingai; do for r in "${res[@]}"; do for mode in "${modes[@]}"; do for a in "${air[@]}"; do
    printf '%s\t%s\t%s\t%s\n' "$(basename "$m" .map) $r" "--map $m --map-resolution $r" "$mode" "$a"
  done; done; done; done
}

one() {
  local name=$1 map=$2 mode=$3 air=$4
  local id dir limit t0=$SECONDS row
  id=$(echo "$name $mode $air" | tr ' /' '__')
  dir="$out/runs/$id"
  # The map's area from `info` (cells at the file's resolution).
  # shellcheck disable=SC2086
  limit=$("$bin" info $map | jq '['"$max_time"', 120 + (.width * .height * .resolution * .resolution / '"$m2_per_s"' | floor)] | min' 2>/dev/null || echo 300)
  # shellcheck disable=SC2086
  if "$bin" run $map --mode "$mode" $air --config "$config" --time-limit "$limit" --out "$dir" > "$dir.json" 2> "$dir.stderr"; then
    row=$(jq -r '[.final_progress, .coverage.team, (.t95_s // "-"), .end_reason, .collisions, (.planning_ms.ugv.mean // "-"), (.planning_ms.uav.mean // "-")] | @tsv' "$dir.json")
  else
    row=$(printf 'error\t-\t-\t%s\t-\t-\t-' "$(tail -1 "$dir.stderr" | sed 's/^coexplore: error: //' | cut -c1-90)")
  fi
  printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$name" "$mode" "${air:-}" "$row" "$((SECONDS - t0))" "$limit" > "$dir.row"
}

start=$SECONDS
while IFS=$'\t' read -r name map mode air; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
  one "$name" "$map" "$mode" "$air" &
done < <(cases)
wait
{
  printf 'map\tmode\tairspace\tfinal_progress\tcoverage\tt95_s\tend_reason\tcollisions\tugv_plan_ms\tuav_plan_ms\twall_s\ttime_limit_s\n'
  cat "$out"/runs/*.row | sort
} > "$out/corpus.tsv"
awk -F'\t' 'NR == 1 { print "| " $1 " | " $2 " | " $3 " | progress | coverage | T95 (s) | end | coll. | UGV ms | wall (s) |"; print "|---|---|---|---|---|---|---|---|---|---|"; next }
            { p = $4; if (p != "error") p = sprintf("%.3f", p); c = $5; if (c != "-") c = sprintf("%.3f", c); t = $6; if (t != "-") t = sprintf("%.1f", t);
              u = $9; if (u != "-") u = sprintf("%.1f", u);
              print "| " $1 " | " $2 " | " ($3 == "" ? "-" : "yes") " | " p " | " c " | " t " | " $7 " | " $8 " | " u " | " $11 " |" }' "$out/corpus.tsv"
echo "corpus: $(($(wc -l < "$out/corpus.tsv") - 1)) runs, $(awk -F'\t' 'NR > 1 && $8 != "-" && $8 > 0' "$out/corpus.tsv" | wc -l) with a collision, $((SECONDS - start)) s wall" >&2
if [ "$check" = 1 ]; then
  bad=$(awk -F'\t' 'NR > 1 && ($4 == "error" || $8 > 0)' "$out/corpus.tsv")
  [ -z "$bad" ] || { echo "corpus: runs with an error or a collision:"; echo "$bad"; exit 1; } >&2
fi
