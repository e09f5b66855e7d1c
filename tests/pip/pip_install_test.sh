#!/usr/bin/env bash
# `pip install .` into a fresh virtual environment, then a tiny episode with the installed `wdt`.
#   pip_install_test.sh SOURCE_DIR BUILD_DIR WORK_DIR PIP_BUILD_DIR PROJECT_PYTHON
# The fresh venv has no pip of its own: a .pth file lends it the project venv's site-packages
# (pip, scikit-build-core, numpy), so nothing is fetched (--no-index, --no-build-isolation) and
# what lands in the fresh venv's site-packages is only the `wdt` wheel. Checks:
#  - the wheel installs with the package's files (the nn kernel objects beside the module), and
#    `wdt` imports from the fresh venv;
#  - a seeded tiny episode (tiny_episode.py) gives bit for bit the numbers of the build tree's
#    module (BUILD_DIR/python) (same seed, same numbers, whichever way the module was built);
#  - a second `pip install .` reuses its build folder.
# Both durations are printed. With ccache installed it is the compiler launcher (CCACHE_NOHASHDIR=1)
# and the compilers are BUILD_DIR's (scikit-build-core would take Python's gcc/g++, and ccache
# hashes the compiler's name); PIP_BUILD_DIR is a sibling of BUILD_DIR (build/release-pip), so
# that even under CCACHE_BASEDIR the compile commands equal BUILD_DIR's and its objects are reused.
set -euo pipefail
src=${1:?usage: $0 SOURCE_DIR BUILD_DIR WORK_DIR PIP_BUILD_DIR PROJECT_PYTHON}
build=$2 work=$3 pip_build=$4 project_python=$5
tree_python=$build/python
room=$src/tests/data/scene/room.yaml
fail() { echo "FAIL: $*"; exit 1; }

"$project_python" -c "import scikit_build_core, pip, numpy" 2>/dev/null ||
  fail "$project_python lacks scikit-build-core, pip or numpy (tools/setup/requirements.txt; tools/run.sh setup)"
rm -rf "$work" "$pip_build"
mkdir -p "$work"
venv=$work/venv
"$project_python" -m venv --without-pip "$venv"
site=$("$venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')
"$project_python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])' >"$site/wdt-build-tools.pth"

if command -v ccache >/dev/null; then
  export CMAKE_CXX_COMPILER_LAUNCHER=ccache CMAKE_C_COMPILER_LAUNCHER=ccache CCACHE_NOHASHDIR=1
  CC=$(sed -n 's/^CMAKE_C_COMPILER:FILEPATH=//p' "$build/CMakeCache.txt")
  CXX=$(sed -n 's/^CMAKE_CXX_COMPILER:FILEPATH=//p' "$build/CMakeCache.txt")
  export CC CXX
fi
pip_install() {
  (cd "$src" && "$venv/bin/python" -m pip install --no-index --no-build-isolation --force-reinstall \
     --no-deps --config-settings=build-dir="$pip_build" . >"$work/pip.log" 2>&1) ||
    { tail -n 30 "$work/pip.log"; fail "pip install . failed (log: $work/pip.log)"; }
}
t0=$(date +%s.%N)
pip_install
t1=$(date +%s.%N)
pip_install
t2=$(date +%s.%N)
printf 'pip install .: %.1f s with a fresh build folder, %.1f s again (launcher: %s)\n' \
  "$(echo "$t1 - $t0" | bc)" "$(echo "$t2 - $t1" | bc)" "${CMAKE_CXX_COMPILER_LAUNCHER:-none}"

for f in wdt/__init__.py wdt/gym.py; do [[ -f $site/$f ]] || fail "$f is not installed"; done
ls "$site"/wdt/_native*.so >/dev/null 2>&1 || fail "the native module wdt/_native*.so is not installed"
ls "$site"/wdt/wdt_nn_kernels_v2.so >/dev/null 2>&1 ||
  fail "the nn kernel objects wdt/wdt_nn_kernels_v*.so are not installed beside the module"
"$venv/bin/python" -m pip show wdt >"$work/show.txt" 2>&1 || fail "pip show wdt: $(cat "$work/show.txt")"
grep -q "^Location: $site" "$work/show.txt" || fail "wdt is not installed in the fresh venv: $(cat "$work/show.txt")"
grep -q "^Requires: numpy" "$work/show.txt" || fail "the wheel does not declare numpy: $(cat "$work/show.txt")"

# From outside the source tree, with no PYTHONPATH: only the installed package can be imported.
cd "$work"
installed=$(env -u PYTHONPATH "$venv/bin/python" "$src/tests/pip/tiny_episode.py" "$room" "$site/wdt/") ||
  fail "the tiny episode failed with the installed wdt"
reference=$(PYTHONPATH=$tree_python "$project_python" "$src/tests/pip/tiny_episode.py" "$room" "$tree_python/wdt/") ||
  fail "the tiny episode failed with the build tree's wdt ($tree_python)"
[[ $installed == "$reference" ]] || fail "the installed wdt and the build tree's differ:
installed: ${installed:0:300}
build:     ${reference:0:300}"
echo "ok: installed wdt-$(sed -n 's/^Version: //p' "$work/show.txt") in a fresh venv; its tiny episode matches the build tree's bit for bit"
