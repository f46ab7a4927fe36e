#!/usr/bin/env bash
# Installs the Debian packages that coexplore's build, tests and tools need.
# Idempotent: does nothing when every package is present. Works as root or through sudo.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libpng-dev libcairo2-dev fonts-dejavu-core
  libgtest-dev libbenchmark-dev
  clang libclang-rt-14-dev libfuzzer-14-dev
  jq python3  # python3: scripts/teams.py, eta_experiment.py and tests/scripts/
  # ROS 1 (Debian's): the nodes in ros/, run --bag, and the closed-loop test's roscore and roslaunch.
  ros-core ros-core-dev python3-roslaunch python3-rosbag python3-nav-msgs python3-sensor-msgs python3-geometry-msgs
  libnav-msgs-dev libsensor-msgs-dev libgeometry-msgs-dev libtrajectory-msgs-dev libvisualization-msgs-dev
  libdiagnostic-msgs-dev libtf2-ros-dev libtf2-msgs-dev librosbag-dev librosbag-storage-dev
  pluginlib-dev libclass-loader-dev librcpputils-dev librcutils-dev libament-index-cpp-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "setup: installing ${missing[*]}" >&2
if [ "$(id -u)" -eq 0 ]; then sudo_cmd=(); else sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
