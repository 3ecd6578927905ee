#!/usr/bin/env bash
# python/ci.sh PREFIX -- installs the Python package into a fresh virtual
# environment over Debian's Python and runs its tests against the libraries
# and programs installed in PREFIX (an install prefix, e.g. the usr of a
# DESTDIR staging root). Nothing comes from PyPI: the Debian packages below,
# then `pip install --no-index --no-build-isolation`. Leaves nothing in the
# tree.
set -euo pipefail
if (($# != 1)) || [[ ! -d $1 ]]; then
  echo "usage: $0 PREFIX   (the directory holding lib/libvof.so.0, bin/mmale, ...)" >&2
  exit 2
fi
prefix=$(cd "$1" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
start=$SECONDS

# The Debian packages it needs are in .ci/install-deps (python3-venv,
# python3-wheel, python3-cffi, python3-numpy, python3-pytest,
# python3-matplotlib).
missing=()
for p in python3-venv python3-wheel python3-cffi python3-numpy python3-pytest python3-matplotlib; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} > 0)); then
  echo "python/ci.sh: missing Debian packages ${missing[*]}: run .ci/install-deps" >&2
  exit 1
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Build from a clean copy: setuptools builds in the source tree and would
# leave build/ and *.egg-info there (and reuse stale ones).
mkdir "$work/package"
cp -r "$here/pyproject.toml" "$here/README.md" "$here/src" "$work/package/"
find "$work/package" \( -name '*.egg-info' -o -name __pycache__ \) -prune -exec rm -rf {} +

/usr/bin/python3 -m venv --system-site-packages "$work/venv"
"$work/venv/bin/python" -m pip install --quiet --no-index --no-build-isolation "$work/package"
echo "python/ci.sh: installed $("$work/venv/bin/python" -m pip list 2>/dev/null | grep '^mmale ')"

MMALE_PREFIX="$prefix" "$work/venv/bin/python" -m pytest -ra -p no:cacheprovider "$here/tests"
echo "python/ci.sh: finished in $((SECONDS - start)) s"
