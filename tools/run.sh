#!/usr/bin/env bash
# WDT's one entry point: installs what is missing, builds, then runs a job.
#   tools/run.sh bench [wdt_bench args]   build, then wdt_bench --maps P..U --seeds 20
#   tools/run.sh test                     build, then ctest and pytest (the CI command)
#   tools/run.sh train [OUT_DIR]          build, then train the shipped learned models (tools/train_shipped.sh)
#   tools/run.sh setup                    install + build only
# Re-running is fast: apt is asked only for missing packages, pip only when the pinned
# requirements change, and CMake/Ninja rebuild only what changed.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
JOB="${1:-setup}"; shift || true
PRESET="${WDT_PRESET:-release}"
BUILD="$ROOT/build/$PRESET"
VENV="$ROOT/.venv"

say() { printf '[wdt] %s\n' "$*" >&2; }

install_apt() {
  local missing=()
  while read -r pkg; do
    [[ -z "$pkg" || "$pkg" == \#* ]] && continue
    if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$pkg")
    fi
  done < tools/setup/apt-packages.txt
  if ((${#missing[@]} == 0)); then return 0; fi
  if [[ $(id -u) -ne 0 ]]; then
    say "missing Debian packages; run this, then re-run tools/run.sh:"
    echo "sudo apt-get install -y --no-install-recommends ${missing[*]}"
    exit 1
  fi
  say "installing ${#missing[@]} Debian packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

python_for_venv() {
  # Prefer the interpreter on PATH (CI's machine has CPython 3.11), fall back to Debian's.
  command -v python3 || echo /usr/bin/python3
}

install_venv() {
  local stamp="$VENV/.wdt-requirements.sha"
  local want
  want="$(sha256sum tools/setup/requirements.txt tools/train_py/pyproject.toml | sha256sum | cut -c1-16)"
  if [[ -x "$VENV/bin/python" && -f "$stamp" && "$(cat "$stamp")" == "$want" ]]; then return 0; fi
  say "creating the Python environment in .venv (torch CPU use, pinned versions)"
  "$(python_for_venv)" -m venv "$VENV"
  "$VENV/bin/pip" install -q --upgrade pip==24.3.1
  "$VENV/bin/pip" install -q -r tools/setup/requirements.txt
  "$VENV/bin/pip" install -q --no-deps --no-build-isolation -e tools/train_py
  echo "$want" > "$stamp"
}

build() {
  # ccache keys without the build folder's path, so that tests/pip's `pip install .` (its own
  # folder, same flags) reuses these objects.
  export CCACHE_NOHASHDIR=1
  if [[ ! -f "$BUILD/build.ninja" ]]; then
    cmake --preset "$PRESET" -DPython3_EXECUTABLE="$VENV/bin/python" >/dev/null
  fi
  say "building ($PRESET)"
  cmake --build "$BUILD" -j "$(nproc)"
  # Make the native module importable from the venv (package `wdt` under build/<preset>/python).
  local site
  site="$("$VENV/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')"
  echo "$BUILD/python" > "$site/wdt-native.pth"
}

install_apt
install_venv
build
case "$JOB" in
  setup) ;;
  bench)
    if [[ -x "$BUILD/bench/wdt_bench" ]]; then
      if (($# == 0)); then set -- --maps P..U --seeds 20; fi
      exec "$BUILD/bench/wdt_bench" "$@"
    else
      say "wdt_bench is not built yet; showing the maps instead"
      exec "$BUILD/src/apps/wdt_mapgen" --check maps
    fi ;;
  train)
    exec tools/train_shipped.sh "$@" ;;
  test)
    say "ctest"
    ctest --test-dir "$BUILD" --output-on-failure -j 2
    say "pytest"
    (cd tools/train_py && "$VENV/bin/python" -m pytest -q)
    say "fuzzing the .wdtm reader for ${WDT_FUZZ_SECONDS:-15} s (libFuzzer)"
    tools/fuzz_wdtm.sh "${WDT_FUZZ_SECONDS:-15}" 2>&1 | tail -n 3 ;;
  *) say "unknown job '$JOB' (bench, train, test, setup)"; exit 2 ;;
esac
