#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Makes a fresh Debian 12 machine ready, builds the package, then runs one job:
#   bash scripts/bootstrap.sh run    # build + the main job: a headless localisation run on a bundled scenario
#   bash scripts/bootstrap.sh test   # build + every test (gtest and rostest) through ctest, then the check build:
#                                    # the whole package with Clang (-Werror) and ASan + UBSan, and its ctest
#   bash scripts/bootstrap.sh build  # build only
# Idempotent: only missing Debian packages are installed; a second call with everything present is fast.
# Environment: AJL_BUILD_DIR [build], AJL_JOBS [nproc], AJL_CHECK_BUILD [1] (0: the test job skips the check build;
# CI always runs it), AJL_CHECK_BUILD_DIR [<build dir>/check: below build/, where rosrun never looks].
set -euo pipefail

job="${1:-build}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${AJL_BUILD_DIR:-$here/build}"
check_dir="${AJL_CHECK_BUILD_DIR:-$build_dir/check}"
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

# build DIR [cmake options...]: configure (log in DIR/cmake-configure.log) and make; the test job also makes the tests.
build() {
  local dir="$1"
  shift
  mkdir -p "$dir"
  echo "[bootstrap] building in $dir with $jobs jobs"
  cmake -S "$here" -B "$dir" -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 "$@" >"$dir/cmake-configure.log" 2>&1 \
    || { cat "$dir/cmake-configure.log"; exit 1; }
  make -C "$dir" -j"$jobs" --no-print-directory
  if [ "$job" = "test" ]; then
    make -C "$dir" -j"$jobs" --no-print-directory tests
  fi
}

# run_tests DIR: every test of that build with its own devel space sourced. ctest exits non-zero when any test
# fails (catkin_make run_tests would not).
run_tests() {
  (
    set +u
    # shellcheck disable=SC1091
    source "$1/devel/setup.bash"
    set -u
    cd "$1"
    ctest --output-on-failure
  )
}

install_missing_packages
build "$build_dir"

case "$job" in
  build) ;;
  run)
    # shellcheck disable=SC1091
    set +u; source "$build_dir/devel/setup.bash"; set -u
    exec bash "$here/scripts/main_job.sh"
    ;;
  test)
    run_tests "$build_dir"
    if [ "${AJL_CHECK_BUILD:-1}" != "0" ]; then
      # The whole package again with Debian's Clang, warnings as errors, and ASan + UBSan (CMakeLists.txt,
      # AJL_SANITIZE): its suite runs the instrumented nodes under rostest and fails on any sanitizer report.
      start=$SECONDS
      build "$check_dir" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DAJL_WERROR=ON -DAJL_SANITIZE=ON
      echo "[bootstrap] check build (clang, -Werror, ASan + UBSan): $((SECONDS - start)) s"
      start=$SECONDS
      run_tests "$check_dir"
      echo "[bootstrap] sanitized test run: $((SECONDS - start)) s"
    fi
    ;;
  *) echo "usage: $0 [build|run|test]" >&2; exit 2 ;;
esac
