#!/usr/bin/env bash
# Installs the Debian packages platoon needs, only those that are missing. Safe to re-run.
# Needs root (or sudo) only when something is missing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libvisp-dev libopencv-dev libapriltag-dev libeigen3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  gnuplot-nox
  povray             # an independent ray tracer: the validation set and its camera-convention test
  visp-images-data   # ViSP's own test images (AprilTag benchmark, real marker-free footage) used by the tests
  # The sanitizer and fuzzing build (PLATOON_SANITIZE=ON scripts/test.sh): clang with its
  # sanitizer runtimes, libFuzzer, and LLVM's OpenMP (ViSP's config adds -fopenmp).
  clang libclang-rt-14-dev libfuzzer-14-dev libomp-14-dev
  clang-format-14    # the code style, checked by the test format.check (scripts/check_format.sh)
  # ROS 1 (Debian's own, roscpp 1.15): the follower and simulator nodes (ros/) and rosbag footage.
  libroscpp-dev librosbag-dev librosbag-storage-dev libsensor-msgs-dev libgeometry-msgs-dev
  libstd-msgs-dev libdiagnostic-msgs-dev libcv-bridge-dev libimage-transport-dev
  ros-core python3-rosmaster python3-rostopic python3-rosbag python3-roslaunch python3-rosnode python3-roslib
  python3-geometry-msgs python3-sensor-msgs python3-diagnostic-msgs
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then sudo="sudo"; else
    echo "install-deps: missing packages and not root: ${missing[*]}" >&2
    exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
