#!/usr/bin/env bash
# An installed mbgen needs neither its source nor its build tree: install into a
# prefix, move the prefix elsewhere, then run chinup, gait and generate from it
# with the source and build trees gone (covered by empty folders in a private
# mount namespace, so that nothing of them can be read).
# Usage: relocation_test.sh BUILD_DIR SOURCE_DIR. Exit 77 (skipped) where this
# user cannot make a mount namespace.
set -euo pipefail
build=$(realpath "$1")
source=$(realpath "$2")
if ! unshare -m --propagation private true 2>/dev/null; then
  echo "relocation: cannot create a mount namespace here (needs root): skipped"
  exit 77
fi
work=$(mktemp -d /tmp/mbgen-relocation.XXXXXX)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/installed" >"$work/install.log"
mv "$work/installed" "$work/prefix"
prefix=$work/prefix

# no path of the build machine compiled in
for tree in "$source" "$build"; do
  if grep -q -a -F "$tree" "$prefix/bin/mbgen"; then
    echo "relocation: $prefix/bin/mbgen contains the path $tree"
    exit 1
  fi
done

unshare -m --propagation private bash -euo pipefail -s "$source" "$build" "$prefix" "$work" <<'INNER'
source=$1 build=$2 prefix=$3 work=$4
# the build tree may lie inside the source tree: cover it first
mount -t tmpfs none "$build"
mount -t tmpfs none "$source"
if [ -n "$(ls -A "$source")" ]; then echo "relocation: the source tree is still visible"; exit 1; fi
cd "$work"
"$prefix/bin/mbgen" chinup --out "$work/chinup" >"$work/chinup.txt" 2>"$work/chinup.err"
"$prefix/bin/mbgen" gait --out "$work/gait" >"$work/gait.txt" 2>"$work/gait.err"
"$prefix/bin/mbgen" generate "$prefix/share/mbgen/models/chinup14.yaml" --out "$work/gen" >"$work/gen.txt" 2>"$work/gen.err"
for f in chinup/chinup_C.csv chinup/chinup_summary.csv gait/gait.csv gen/chinup14.hpp gen/chinup14/inverse_dynamics.hpp; do
  if [ ! -s "$work/$f" ]; then
    echo "relocation: $f was not written; the runs printed:"
    cat "$work"/*.err
    ls -R "$work" | head -50
    exit 1
  fi
done
grep -q "E_abs\|subject" "$work/chinup.txt" || { echo "relocation: no chin-up table on stdout"; cat "$work/chinup.txt"; exit 1; }
echo "relocation: chinup, gait and generate ran from the moved prefix with the source and build trees hidden"
INNER
