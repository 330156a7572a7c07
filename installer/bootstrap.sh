#!/usr/bin/env bash
# Stewart Designer from a fresh Debian 12 machine, as root (or with sudo available):
#   installer/bootstrap.sh run [DESIGN]   install what is missing, build, start the GUI on DESIGN
#                                         (default: the study's tabletop design)
#   installer/bootstrap.sh test           install what is missing, build, run the whole test suite headlessly,
#                                         then the core and CLI tests under ASan + UBSan and a short run of
#                                         every fuzz target (check asan-core, check fuzz)
#   installer/bootstrap.sh package        install what is missing, build, make the Debian package with CPack
#                                         (build/pkg/package/stewart-designer_<version>_<arch>.deb, hardened)
#                                         and validate it (desktop-file-validate, appstreamcli, lintian)
#   installer/bootstrap.sh check asan       the whole suite under AddressSanitizer + UBSan (build/asan, Xvfb)
#   installer/bootstrap.sh check asan-core  the core and CLI tests under ASan + UBSan (build/asan-core, no GUI)
#   installer/bootstrap.sh check tsan       the multi-threaded parts under ThreadSanitizer (build/tsan)
#   installer/bootstrap.sh check fuzz [S]   build the libFuzzer targets with clang (build/fuzz) and run each
#                                           one; S > 0: S seconds per target from the stored corpus, else the
#                                           short run of the test suite (skipped with a message without clang)
# Extra arguments after a check go to ctest (e.g. -R test_map). Sanitizer reports fail the test; the
# suppressions (third-party code only, each with its reason) are in tests/sanitizers.
# Environment: BUILD_DIR (default build/release), PACKAGE_BUILD_DIR (default build/pkg), JOBS (default:
# number of cores).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
mode=${1:-}
build_dir=${BUILD_DIR:-build/release}
jobs=${JOBS:-$(nproc)}
design_default=resources/designs/tabletop-sos.stewart.json

# Every Debian package the project needs (core, GUI, tests, benchmarks, headless X server).
packages=(
  cmake ninja-build g++ pkg-config
  libeigen3-dev libnlopt-dev libnlopt-cxx-dev nlohmann-json3-dev libbenchmark-dev libboost-dev
  qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev qt6-charts-dev qt6-svg-dev qt6-qpa-plugins
  libvtk9-dev libx11-dev libgl-dev libgl1-mesa-dri
  xvfb xauth fonts-dejavu-core
  poppler-utils # pdftotext and pdftocairo: tests/app/test_cli_report reads the report PDF back
  clang-14 libclang-rt-14-dev # libFuzzer and clang's sanitizer runtimes: the fuzz targets of tests/fuzz
  # The Debian package: dpkg-shlibdeps (dpkg-dev), the PNG icons (librsvg2-bin), and its validators.
  dpkg-dev librsvg2-bin desktop-file-utils appstream lintian
  # The Python module stewart_designer (python/, docs/python.md), its tests (pytest) and sweeps (Dask, pandas,
  # h5py checkpoints, tqdm progress); matplotlib for the tour's plots.
  pybind11-dev python3-dev python3-numpy python3-pytest python3-pandas python3-dask python3-distributed
  python3-h5py python3-tqdm python3-matplotlib
)

install_missing() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    echo "bootstrap: installing ${missing[*]}"
    local sudo=""
    [ "$(id -u)" -eq 0 ] || sudo=sudo
    $sudo apt-get update -q
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
  fi
}

# ccache as the compiler launcher, when it is installed.
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi

# The release build of run, test and package (the one CI makes): warnings are errors.
build() {
  cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSTEWART_WARNINGS_AS_ERRORS=ON "${launcher[@]}"
  cmake --build "$build_dir" -j "$jobs"
}

# The package's build (`package`): the release build with Debian's hardening flags, in its own folder
# (PACKAGE_BUILD_DIR, default build/pkg) so that the plain release build (run, test, CI) keeps CMake's
# flags. The flags are dpkg-buildflags' with hardening=+all: -D_FORTIFY_SOURCE=2 (CPPFLAGS; CMake does not
# read CPPFLAGS, so it goes with CXXFLAGS), -fstack-protector-strong, -Wformat -Werror=format-security,
# -Wl,-z,relro and -Wl,-z,now; without its -g and -O2 (the Release type's -O3 is the
# project's optimisation, and CPack strips the programs anyway). No compiler version string goes into a
# .comment section: -fno-ident for our objects, and CPack strips with installer/strip-like-dh.sh, which
# removes .comment and .note as dh_strip does (the C runtime's crtbegin.o brings one). Only what the package
# holds is built (no tests, no benchmarks).
package_build_dir=${PACKAGE_BUILD_DIR:-build/pkg}
package_flags() {
  local flag kept=()
  for flag in $(DEB_BUILD_MAINT_OPTIONS=hardening=+all dpkg-buildflags --get "$1"); do
    [ "$flag" = -g ] || [ "$flag" = -O2 ] || kept+=("$flag")
  done
  echo "${kept[*]}"
}
package_build() {
  local cppflags cflags cxxflags ldflags
  cppflags=$(package_flags CPPFLAGS)
  cflags="$cppflags $(package_flags CFLAGS) -fno-ident"
  cxxflags="$cppflags $(package_flags CXXFLAGS) -fno-ident"
  ldflags=$(package_flags LDFLAGS)
  cmake -S . -B "$package_build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSTEWART_WARNINGS_AS_ERRORS=ON \
    -DSTEWART_BUILD_TESTS=OFF -DSTEWART_BUILD_BENCHMARKS=OFF \
    "-DCMAKE_C_FLAGS=$cflags" "-DCMAKE_CXX_FLAGS=$cxxflags" \
    "-DCMAKE_EXE_LINKER_FLAGS=$ldflags" "-DCMAKE_SHARED_LINKER_FLAGS=$ldflags" "-DCMAKE_MODULE_LINKER_FLAGS=$ldflags" \
    "-DCMAKE_STRIP=$here/installer/strip-like-dh.sh" "${launcher[@]}"
  cmake --build "$package_build_dir" -j "$jobs"
}

# A preset's build, through ccache when it is installed.
build_preset() {
  local preset=$1
  shift
  cmake --preset "$preset" "${launcher[@]}" >/dev/null
  cmake --build "build/$preset" -j "$jobs" "$@"
}

# How every sanitizer run reports: a report fails the test (non-zero exit), with a stack.
sanitizer_environment() {
  local supp=$here/tests/sanitizers
  export ASAN_OPTIONS=detect_leaks=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1
  export LSAN_OPTIONS=suppressions=$supp/lsan.supp:print_suppressions=0
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:suppressions=$supp/ubsan.supp
  # ignore_noninstrumented_modules: Debian's Qt is not built with TSan; its own futex-based locks (QMutex,
  # QThread::wait) are invisible to TSan, so accesses made inside the Qt libraries (QtTest's watchdog thread
  # tearing down its QWaitCondition) would look like races. Our code is instrumented and fully checked.
  export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:ignore_noninstrumented_modules=1:suppressions=$supp/tsan.supp
  # QtTest's watchdog (5 min per test function by default) would stop a sanitized test that is merely slow.
  export QTEST_FUNCTION_TIMEOUT=1800000
}

# The multi-threaded parts: the worker pool's users in the core (maps, workspace, dexterity) and the CLI's
# maps, and the GUI's background jobs (JobRunner, the workspace shape, the heat map, the Analysis panel's
# dexterity, the leg-length panel's assembly modes, the Dynamics dock's runs, the autosave's writes). Only
# these targets are built in build/tsan.
tsan_suites=(test_map test_workspace test_workspace_grid test_dexterity test_cli_maps test_job_runner
  test_gui_workspace_shape test_heatmap test_gui_panels test_gui_leg_lengths test_gui_dynamics test_gui_autosave)
tsan_tests="^($(
  IFS='|'
  echo "${tsan_suites[*]}"
))\$"

have_libfuzzer() {
  command -v clang++-14 >/dev/null && [ -f "$(clang++-14 -print-file-name=libclang_rt.fuzzer-x86_64.a)" ]
}

check() {
  local what=${1:-}
  shift || true
  sanitizer_environment
  case "$what" in
  asan)
    build_preset asan
    export LIBGL_ALWAYS_SOFTWARE=1
    xvfb-run -a -s "-screen 0 1600x1000x24 -nolisten tcp" \
      ctest --test-dir build/asan --output-on-failure -j "$jobs" --timeout 1800 -E '^test_core_package$' "$@"
    ;;
  asan-core)
    build_preset asan-core
    ctest --test-dir build/asan-core --output-on-failure -j "$jobs" --timeout 1800 -L 'core|cli|fuzz' \
      -E '^test_core_package$' "$@"
    ;;
  tsan)
    build_preset tsan --target "${tsan_suites[@]}"
    export LIBGL_ALWAYS_SOFTWARE=1
    xvfb-run -a -s "-screen 0 1600x1000x24 -nolisten tcp" \
      ctest --test-dir build/tsan --output-on-failure -j "$jobs" --timeout 1800 -R "$tsan_tests" "$@"
    ;;
  fuzz)
    if ! have_libfuzzer; then
      echo "bootstrap: fuzzing skipped: clang++-14 with libFuzzer (packages clang-14, libclang-rt-14-dev) is not installed"
      return 0
    fi
    local seconds=${1:-0}
    [ $# -eq 0 ] || shift
    build_preset fuzz
    if [ "$seconds" -gt 0 ]; then
      STEWART_FUZZ_SECONDS=$seconds ctest --test-dir build/fuzz --output-on-failure -j "$jobs" -L fuzz --timeout 0 -V "$@"
    else
      ctest --test-dir build/fuzz --output-on-failure -j "$jobs" -L fuzz --timeout 900 "$@"
    fi
    ;;
  *)
    echo "usage: installer/bootstrap.sh check asan | asan-core | tsan | fuzz [SECONDS] [ctest arguments]" >&2
    exit 2
    ;;
  esac
}

case "$mode" in
run)
  install_missing
  build
  design=${2:-$design_default}
  if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ -x "$build_dir/app/gui/stewart-designer" ]; then
    exec "$build_dir/app/gui/stewart-designer" "$design"
  fi
  echo "bootstrap: no display (DISPLAY is not set); showing the design on the command line instead."
  "$build_dir/app/stewart-cli" analyze "$design"
  echo
  "$build_dir/app/stewart-cli" size "$design"
  if [ -x "$build_dir/app/gui/stewart-designer" ]; then
    xvfb-run -a -s "-screen 0 1600x1000x24" "$build_dir/app/gui/stewart-designer" --screenshot "$build_dir/screenshot.png" "$design" \
      && echo "bootstrap: GUI screenshot written to $build_dir/screenshot.png"
  fi
  ;;
test)
  install_missing
  build
  # One X server around the whole run (render tests need X; VTK has no EGL/OSMesa here); software GL for
  # reproducible images.
  export LIBGL_ALWAYS_SOFTWARE=1
  xvfb-run -a -s "-screen 0 1600x1000x24 -nolisten tcp" \
    ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" --timeout 900
  # Memory errors and undefined behaviour in the core and CLI (the GUI's full run: check asan), and every
  # parser of outside input fuzzed briefly.
  check asan-core
  check fuzz
  ;;
check)
  shift
  check "$@"
  ;;
package)
  # stewart-designer_<version>_<arch>.deb in $build_dir/package (CPack), then validated (docs/packaging.md).
  install_missing
  package_build
  rm -f "$package_build_dir"/package/stewart-designer_*_*.deb
  cpack --config "$package_build_dir/CPackConfig.cmake" -B "$package_build_dir/package"
  deb=$(ls "$package_build_dir"/package/stewart-designer_*_*.deb)
  desktop-file-validate installer/stewart-designer.desktop
  appstreamcli validate --no-net --explain "$package_build_dir/installer/stewart-designer.metainfo.xml"
  # Every tag is shown (pedantic, info and experimental included); errors and warnings fail the build. The
  # tags that remain are listed in docs/packaging.md (false positives a maintainer would override).
  lintian --pedantic --display-info --display-experimental --fail-on error,warning "$deb"
  echo "bootstrap: package $deb"
  ;;
*)
  echo "usage: installer/bootstrap.sh run [DESIGN] | test | package | check asan|asan-core|tsan|fuzz [...]" >&2
  exit 2
  ;;
esac
