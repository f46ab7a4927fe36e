#!/usr/bin/env bash
# The closed loop over a real roscore on a free loopback port: coexplore_sim + coexplore_mapper +
# coexplore_explorer in lockstep (roslaunch coexplore sim.launch) against `coexplore run` with the
# same world, seed and configuration. Checks, for the maze at seed 1 with one UGV and one UAV
# to 60 s of simulated time, and with 2 UGVs + 2 UAVs to 30 s:
#   - progress.csv equal byte for byte (the progress at every frame, 60 s included);
#   - summary.json equal in final_progress, t95_s, sim_time_s, collisions, end_reason and, per
#     vehicle, its start, path length and emergency stops;
#   - every trajectory the sim followed ends where the run's trajectory of the same vehicle and
#     step ends (run's from its --bag, read with the rosbag API);
#   - no collision;
# then bad messages to a running mapper and explorer: rejected with warnings, no crash; then an
# explorer killed and restarted in the middle of a lockstep run: the run goes on; and run's bag
# replays with rosbag play.
# Usage: closed_loop.sh --build DIR --out DIR [--config FILE]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
build="" out="" config="$repo/configs/paper.yaml"
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --config) config=$2; shift 2 ;;
    *) echo "closed_loop.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
[ -n "$build" ] && [ -n "$out" ] || { echo "usage: closed_loop.sh --build DIR --out DIR" >&2; exit 2; }
build=$(cd "$build" && pwd)
rm -rf "$out"; mkdir -p "$out"; out=$(cd "$out" && pwd)

port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$port ROS_HOSTNAME=127.0.0.1 ROS_HOME="$out/ros_home" ROS_LOG_DIR="$out/ros_log"
export ROS_PACKAGE_PATH="$build/ros"
roscore -p "$port" > "$out/roscore.log" 2>&1 &
core=$!
trap 'kill $core 2>/dev/null; wait $core 2>/dev/null || true' EXIT
for _ in $(seq 1 100); do
  rosparam get /rosdistro > /dev/null 2>&1 && break
  sleep 0.3
done
rosparam get /rosdistro > /dev/null 2>&1 || { echo "closed_loop: roscore did not start on port $port" >&2; cat "$out/roscore.log" >&2; exit 1; }
echo "closed_loop: roscore on 127.0.0.1:$port"

fail=0
check() {  # name ugvs uavs time_limit
  local name=$1 ugvs=$2 uavs=$3 limit=$4
  local loop="$out/$name/ros" direct="$out/$name/run"
  mkdir -p "$direct"
  local t0=$SECONDS
  if ! timeout 600 roslaunch coexplore sim.launch env:=maze seed:=1 ugvs:="$ugvs" uavs:="$uavs" time_limit:="$limit" config:="$config" out:="$loop" \
      > "$out/$name.launch.log" 2>&1; then
    echo "closed_loop: $name: roslaunch failed (log: $out/$name.launch.log)" >&2; tail -20 "$out/$name.launch.log" >&2; fail=1; return
  fi
  local ros_s=$((SECONDS - t0)); t0=$SECONDS
  "$build/coexplore" run --env maze --seed 1 --ugvs "$ugvs" --uavs "$uavs" --time-limit "$limit" --config "$config" --out "$direct" \
      --bag "$direct/run.bag" > /dev/null 2>&1
  local run_s=$((SECONDS - t0))
  [ -f "$loop/summary.json" ] || { echo "closed_loop: $name: the sim wrote no summary" >&2; fail=1; return; }
  if ! cmp -s "$loop/progress.csv" "$direct/progress.csv"; then
    echo "closed_loop: $name: progress.csv differs from run's" >&2; { diff "$loop/progress.csv" "$direct/progress.csv" || true; } | head -5 >&2; fail=1
  fi
  local keys='{final_progress, t95_s, sim_time_s, collisions, end_reason, path_length_m, start, stops: (.planner_events | map_values(.emergency_stops))}'
  jq -S "$keys" "$loop/summary.json" > "$out/$name.ros.json" && jq -S "$keys" "$direct/summary.json" > "$out/$name.run.json" || {
    echo "closed_loop: $name: cannot read the summaries" >&2; fail=1; return; }
  if ! diff "$out/$name.ros.json" "$out/$name.run.json" > "$out/$name.summary.diff"; then
    echo "closed_loop: $name: summary differs from run's:" >&2; cat "$out/$name.summary.diff" >&2; fail=1
  fi
  [ "$(jq .collisions "$loop/summary.json")" = 0 ] || { echo "closed_loop: $name: collisions" >&2; fail=1; }
  /usr/bin/python3 - "$direct/run.bag" "$loop/commands.csv" "$name" <<'PY' || fail=1
import sys, rosbag
bag, csv, name = sys.argv[1:4]
dt = 0.05
run = set()
for topic, m, _ in rosbag.Bag(bag).read_messages():
    if topic.endswith('/trajectory'):
        e = m.points[-1].transforms[0].translation
        run.add((round(m.header.stamp.to_sec() / dt), topic.split('/')[1], repr(e.x), repr(e.y)))
ros = set()
for line in open(csv).read().splitlines()[1:]:
    step, vehicle, command, x, y = line.split(',')
    if command == 'follow':
        ros.add((int(step), vehicle, repr(float(x)), repr(float(y))))
if run != ros:
    print(f"closed_loop: {name}: trajectories differ: {len(run - ros)} only in run, {len(ros - run)} only over ROS", file=sys.stderr)
    sys.exit(1)
print(f"closed_loop: {name}: {len(ros)} trajectories end where run's end")
PY
  echo "closed_loop: $name: progress $(jq .final_progress "$loop/summary.json") at $(jq .sim_time_s "$loop/summary.json") s; wall ${ros_s} s over ROS, ${run_s} s run"
}

# Bad messages reach a running mapper and explorer (no sim): each is rejected with a warning
# naming its topic, and both nodes keep running.
edges() {
  local log="$out/edges.log" lib="$build/ros/coexplore/lib"
  rosparam set /use_sim_time false  # sim.launch left it true, and no /clock runs now
  "$lib/coexplore_mapper" __name:=edges_mapper _width:=20 _height:=20 _resolution:=0.1 _lockstep:=false > "$out/edges.mapper.log" 2>&1 &
  local mapper=$!
  "$lib/coexplore_explorer" __name:=edges_explorer _env:=maze _seed:=1 _lockstep:=false > "$log" 2>&1 &
  local explorer=$!
  sleep 2
  rostopic pub -1 /ugv/odom nav_msgs/Odometry "{header: {stamp: {secs: 5}, frame_id: odom}, pose: {pose: {orientation: {w: 1}}}}" >> "$out/edges.pub.log" 2>&1 || true
  rostopic pub -1 /ugv/scan sensor_msgs/LaserScan "{header: {frame_id: ugv/base_link}, ranges: [1.0, 2.0], intensities: [0, 0]}" >> "$out/edges.pub.log" 2>&1 || true
  rostopic pub -1 /uav/camera/points sensor_msgs/PointCloud2 "{header: {frame_id: uav/base_link}}" >> "$out/edges.pub.log" 2>&1 || true
  rostopic pub -1 /map_heights sensor_msgs/Image "{header: {stamp: {secs: 5}, frame_id: map}, width: 3, height: 3, encoding: 32FC1, step: 12, data: [0,0,0,0]}" >> "$out/edges.pub.log" 2>&1 || true
  rostopic pub -1 /map nav_msgs/OccupancyGrid "{header: {stamp: {secs: 5}, frame_id: map}, info: {width: 3, height: 3, resolution: 0.1, origin: {orientation: {w: 1}}}, data: [0, 0, 0, 0, 0, 0, 0, 0, 0]}" >> "$out/edges.pub.log" 2>&1 || true
  sleep 2
  local ok=1
  kill -0 $mapper 2>/dev/null || { echo "closed_loop: edges: the mapper died" >&2; ok=0; }
  kill -0 $explorer 2>/dev/null || { echo "closed_loop: edges: the explorer died" >&2; ok=0; }
  kill $mapper $explorer 2>/dev/null; wait $mapper $explorer 2>/dev/null || true
  grep -q "/map rejected: the height image" "$log" || { echo "closed_loop: edges: no warning for the mismatched height image" >&2; ok=0; }
  grep -q "/ugv/odom rejected: frame 'odom'" "$log" || { echo "closed_loop: edges: no warning for odometry in the wrong frame" >&2; ok=0; }
  grep -q "/uav/camera/points rejected: frame" "$out/edges.mapper.log" || { echo "closed_loop: edges: no warning for the cloud in the wrong frame" >&2; ok=0; }
  [ $ok = 1 ] && echo "closed_loop: edges: bad messages rejected with warnings, both nodes running" || fail=1
}

# An explorer restarted in the middle of a lockstep run picks up from the mapper's latched map:
# the sim sends its frame again, the new explorer answers, the run ends at its time limit with
# no collision (its decisions differ from run's from there: the new coordinator remembers
# nothing of the old one's).
restart() {
  local lib="$build/ros/coexplore/lib" dir="$out/restart"
  rosparam set /use_sim_time false
  local common=(_env:=maze _seed:=2 _config:="$config")
  "$lib/coexplore_sim" __name:=restart_sim "${common[@]}" _time_limit:=100 _out:="$dir" > "$out/restart.sim.log" 2>&1 &
  local sim=$!
  "$lib/coexplore_mapper" __name:=restart_mapper "${common[@]}" > "$out/restart.mapper.log" 2>&1 &
  local mapper=$!
  "$lib/coexplore_explorer" __name:=restart_explorer "${common[@]}" > "$out/restart.explorer1.log" 2>&1 &
  local explorer=$!
  timeout 60 rostopic echo -n 1 /coexplore/progress > /dev/null 2>&1 || true  # the run has begun
  sleep 1
  kill $explorer 2>/dev/null; wait $explorer 2>/dev/null || true
  # Longer than the sim's 2 s before it sends a frame again: without the pause a new explorer
  # that connects quickly answers from the mapper's latched map. And the run lasts 100 s
  # simulated (about 15 s here): with 40 s the run was at 38 s when the explorer was killed
  # (rostopic takes a few seconds to start), so whether the sim had to send its frame again
  # (checked below) depended on the machine's speed (2026-12-18: it failed once on a fresh clone).
  sleep 3
  "$lib/coexplore_explorer" __name:=restart_explorer "${common[@]}" > "$out/restart.explorer2.log" 2>&1 &
  explorer=$!
  local ok=1
  if ! timeout 300 tail --pid=$sim -f /dev/null; then echo "closed_loop: restart: the sim did not finish" >&2; ok=0; fi
  kill $mapper $explorer 2>/dev/null; wait $mapper $explorer 2>/dev/null || true
  [ -f "$dir/summary.json" ] || { echo "closed_loop: restart: no summary" >&2; ok=0; }
  if [ $ok = 1 ]; then
    [ "$(jq .collisions "$dir/summary.json")" = 0 ] || { echo "closed_loop: restart: collisions" >&2; ok=0; }
    case "$(jq -r .end_reason "$dir/summary.json")" in
      "time limit"|"stop_progress reached"|"explored") ;;
      *) echo "closed_loop: restart: ended with $(jq -r .end_reason "$dir/summary.json")" >&2; ok=0 ;;
    esac
    [ "$(jq '.path_length_m.ugv > 1 and .path_length_m.uav > 1' "$dir/summary.json")" = true ] ||
      { echo "closed_loop: restart: the vehicles did not move on" >&2; ok=0; }
    grep -q "sending it again" "$out/restart.sim.log" || { echo "closed_loop: restart: the sim never waited for the new explorer" >&2; ok=0; }
  fi
  [ $ok = 1 ] && echo "closed_loop: restart: the run went on after the explorer was restarted ($(jq .final_progress "$dir/summary.json") at 100 s, no collision)" || fail=1
}

# The bag of `run --bag` replays: rosbag play publishes its belief, odometry and trajectories.
replay() {
  local bag="$out/team_1_1/run/run.bag"
  [ -f "$bag" ] || return 0
  rosparam set /use_sim_time false
  rosbag play -q -r 10 "$bag" > "$out/replay.log" 2>&1 &
  local player=$!
  local ok=1
  for topic in /map /ugv/odom /uav/path; do
    timeout 60 rostopic echo -n 1 --noarr "$topic" > /dev/null 2>&1 || { echo "closed_loop: replay: nothing on $topic" >&2; ok=0; }
  done
  kill $player 2>/dev/null; wait $player 2>/dev/null || true
  [ $ok = 1 ] && echo "closed_loop: replay: rosbag play of run's bag publishes /map, /ugv/odom and /uav/path" || fail=1
}

[ -n "${EDGES_ONLY:-}" ] || check team_1_1 1 1 60
[ -n "${EDGES_ONLY:-}" ] || check team_2_2 2 2 30
[ -n "${EDGES_ONLY:-}" ] || replay
edges
restart
[ $fail = 0 ] && echo "closed_loop: passed"
exit $fail
