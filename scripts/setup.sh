#!/usr/bin/env bash
# Set up matfarm on a fresh Debian/Ubuntu machine: system libraries, a .venv, the package.
#   scripts/setup.sh            runtime only
#   scripts/setup.sh --test     also the test tools and the test services (redis, Blender 3.4.1)
set -euo pipefail
cd "$(dirname "$0")/.."
want_test=0
[ "${1:-}" = "--test" ] && want_test=1

apt_install() {
  local missing=()
  for pkg in "$@"; do dpkg -s "$pkg" >/dev/null 2>&1 || missing+=("$pkg"); done
  [ ${#missing[@]} -eq 0 ] && return 0
  if [ "$(id -u)" != 0 ] || ! command -v apt-get >/dev/null; then
    echo "setup: please install these system packages: ${missing[*]}" >&2
    return 0
  fi
  echo "setup: installing ${missing[*]}"
  apt-get update -qq || true
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
}

# bpy loads these at run time (X/GL client libraries, even when rendering headless);
# matfarm serve starts redis-server when no MATFARM_REDIS_URL is set; bubblewrap is the OS
# sandbox of every Blender child (MATFARM_ISOLATION=strict, docs/sandbox.md).
apt_install libxrender1 libxi6 libxkbcommon0 libsm6 libxfixes3 libxxf86vm1 libegl1 libgl1 \
  redis-server bubblewrap
if [ $want_test = 1 ]; then
  # redis-server for the job store tests; Debian's Blender 3.4.1 is the 3.x fidelity oracle;
  # chromium drives the web UI tests.
  apt_install redis-server blender chromium
fi

PY=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
  "$PY" -m venv .venv
fi
# uv installs the same resolution as pip (all indexes weighed alike, as pip does) from pip's
# own configuration, in parallel: ~25 s here against ~80 s for pip. pip stays the fallback.
uv_args=(--python .venv/bin/python --index-strategy unsafe-best-match --compile-bytecode)
while IFS= read -r setting; do
  key=${setting%%=*}; value=${setting#*=}; value=${value//\'/}
  case "$key" in
    *.find-links) for v in $value; do uv_args+=(--find-links "$v"); done ;;
    *.extra-index-url) for v in $value; do uv_args+=(--extra-index-url "$v"); done ;;
    *.index-url) uv_args+=(--index-url "$value") ;;
    *.constraint) for v in $value; do uv_args+=(--constraint "$v"); done ;;
  esac
done < <(.venv/bin/python -m pip config list 2>/dev/null || true)
install() {  # install ARGS...: with uv when it is there, else with pip
  if [ -x .venv/bin/uv ] || .venv/bin/python -m pip install -q uv >/dev/null 2>&1; then
    .venv/bin/uv pip install -q "${uv_args[@]}" "$@" && return 0
    echo "setup: uv could not install $*; trying pip" >&2
  fi
  .venv/bin/python -m pip install -q --upgrade pip
  .venv/bin/python -m pip install -q "$@"
}
if [ $want_test = 1 ]; then
  install -e ".[test]"
  # the model libraries at pyproject's floors, beside the venv (tests/floor_check.py)
  install --no-deps --upgrade --target .floors -r scripts/floors.txt
else
  install -e .
fi
# matfarm's own bytecode, written once here: where PYTHONDONTWRITEBYTECODE is set (it is on
# this machine) every process (each Ray worker, each Blender child) would compile it again
.venv/bin/python -m compileall -q -j 0 actors api cluster jobs matfarm samplers scoring workers \
  >/dev/null
.venv/bin/python -m compileall -q -l materials >/dev/null
if [ $want_test = 1 ]; then
  # the tests run under CI=true refuse to skip: say here, once, what did not install
  problems=()
  for cmd in redis-server blender chromium bwrap; do
    command -v "$cmd" >/dev/null || problems+=("$cmd (apt package: ${cmd/bwrap/bubblewrap})")
  done
  if command -v blender >/dev/null; then
    version=$(blender --version 2>/dev/null | head -n 1 || true)
    case "$version" in
      "Blender 3.4."*) ;;
      *) problems+=("Debian's Blender 3.4.x as the 3.x oracle (found: ${version:-nothing})") ;;
    esac
  fi
  .venv/bin/python -c "import bpy, ray, redis, peft, schemathesis, transformers" 2>/dev/null \
    || problems+=("the Python test packages (pip install -e '.[test]' failed)")
  if [ ${#problems[@]} -gt 0 ]; then
    echo "setup: the tests need what did not install:" >&2
    printf '  - %s\n' "${problems[@]}" >&2
    exit 1
  fi
fi
echo "setup: done (.venv/bin/matfarm)"
