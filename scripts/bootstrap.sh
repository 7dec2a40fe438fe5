#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Makes a fresh Debian 12 machine ready, builds the package, then runs one job:
#   bash scripts/bootstrap.sh run    # build + the main job: a headless localisation run on a bundled scenario
#   bash scripts/bootstrap.sh test   # build + every test (gtest and rostest) through ctest
#   bash scripts/bootstrap.sh build  # build only
# Idempotent: only missing Debian packages are installed; a second call with everything present is fast.
set -euo pipefail

job="${1:-build}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${AJL_BUILD_DIR:-$here/build}"
jobs="${AJL_JOBS:-$(nproc)}"
# catkin and rostest need Debian's Python, not a pyenv/virtualenv one that may come first on PATH.
export PATH="/usr/bin:/bin:$PATH"

install_missing_packages() {
  local wanted=() missing=()
  read -r -d '' -a wanted < <(sed -e 's/#.*//' -e '/^\s*$/d' "$here/scripts/debian-packages.txt") || true
  for p in "${wanted[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  if [ ${#missing[@]} -eq 0 ]; then
    echo "[bootstrap] all ${#wanted[@]} Debian packages present"
    return
  fi
  echo "[bootstrap] installing ${#missing[@]} missing Debian packages: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

build() {
  echo "[bootstrap] building in $build_dir with $jobs jobs"
  cmake -S "$here" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 >"$build_dir/cmake-configure.log" 2>&1 \
    || { cat "$build_dir/cmake-configure.log"; exit 1; }
  make -C "$build_dir" -j"$jobs" --no-print-directory
  if [ "$job" = "test" ]; then
    make -C "$build_dir" -j"$jobs" --no-print-directory tests
  fi
}

install_missing_packages
mkdir -p "$build_dir"
build
# shellcheck disable=SC1091
set +u; source "$build_dir/devel/setup.bash"; set -u

case "$job" in
  build) ;;
  run) exec bash "$here/scripts/main_job.sh" ;;
  test)
    cd "$build_dir"
    # ctest exits non-zero when any test fails (catkin_make run_tests would not).
    ctest --output-on-failure
    ;;
  *) echo "usage: $0 [build|run|test]" >&2; exit 2 ;;
esac
