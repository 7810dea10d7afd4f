#!/usr/bin/env bash
# Screenshot of the demo in rviz under Xvfb: `make rviz-snapshot` -> demo_out/rviz.png.
# Starts its own X server and ROS master (free display and port), plans once to the demo goal
# on builtin:rescue, waits for rviz to draw, grabs the screen and stops what it started.
set -euo pipefail
out=${1:?usage: rviz_snapshot.sh OUT.png}
settle=${SNAPSHOT_SETTLE:-8}

display=99
while [ -e /tmp/.X11-unix/X$display ] || [ -e /tmp/.X$display-lock ]; do display=$((display + 1)); done
port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("", 0)); print(s.getsockname()[1])')
export DISPLAY=:$display ROS_MASTER_URI=http://localhost:$port
log_dir=$(mktemp -d)
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill -INT "$pid" 2>/dev/null || true; done
  sleep 2
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  rm -rf "$log_dir"
}
trap cleanup EXIT

Xvfb "$DISPLAY" -screen 0 1200x800x24 -nolisten tcp > "$log_dir/xvfb.log" 2>&1 &
pids+=($!)
sleep 1
# Software GL: Xvfb has no GPU.
export LIBGL_ALWAYS_SOFTWARE=1
roslaunch -p "$port" tracked_planner demo.launch rviz:=true goal:=false > "$log_dir/launch.log" 2>&1 &
pids+=($!)

for _ in $(seq 120); do
  rosservice list 2>/dev/null | grep -q '^/tracked_planner/plan$' && break
  sleep 0.5
done
sleep 5  # rviz subscribes to the markers; the planner builds them only for subscribers
echo "rviz-snapshot: planning on builtin:rescue to (5, 0, 0.76)"
rosservice call /tracked_planner/plan "{goal: {header: {frame_id: map}, pose: {position: {x: 5.0, y: 0.0, z: 0.76}, orientation: {w: 1.0}}}, time_limit: 30.0}" \
  > "$log_dir/plan.txt" || { cat "$log_dir/launch.log"; exit 1; }
grep -m1 '^status' "$log_dir/plan.txt"
sleep "$settle"
mkdir -p "$(dirname "$out")"
import -window root "$out"
echo "rviz-snapshot: wrote $out"
