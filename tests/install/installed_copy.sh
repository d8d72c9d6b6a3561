#!/usr/bin/env bash
# Installs the build into a temporary prefix, moves the prefix elsewhere (so nothing can rely
# on the build or source tree's paths), and runs the installed `replay` as a user would:
# `decide` with the default preset and field, and a short `demo` (video, logs, GameController
# log). With `--deb`, builds the Debian package instead and runs the copy unpacked from it.
# Usage: installed_copy.sh BUILD_DIR SCRATCH_DIR [--deb]
set -euo pipefail
build="$1" scratch="$2" mode="${3:-}"
rm -rf "$scratch" && mkdir -p "$scratch"

if [[ "$mode" == "--deb" ]]; then
  (cd "$scratch" && cpack --config "$build/CPackConfig.cmake" -G DEB -B "$scratch/pkg" >/dev/null)
  deb="$(ls "$scratch"/pkg/kicklab_*.deb)"
  depends="$(dpkg-deb -f "$deb" Depends)"
  for lib in libavcodec libavformat libswscale libsqlite3 libyaml-cpp libprotobuf; do
    [[ "$depends" == *"$lib"* ]] || { echo "FAIL: $deb does not depend on $lib: $depends"; exit 1; }
  done
  dpkg-deb -x "$deb" "$scratch/root"
  prefix="$scratch/root/usr"
else
  cmake --install "$build" --prefix "$scratch/prefix" >/dev/null
  mv "$scratch/prefix" "$scratch/moved"
  prefix="$scratch/moved"
fi

for f in bin/replay lib/kicklab/kicklab-media.so share/kicklab/presets/rc15.json share/kicklab/fields/spl2015.json \
         share/kicklab/kick_rules.json share/kicklab/label_schemes/default15.json; do
  [[ -e "$prefix/$f" ]] || { echo "FAIL: $f not installed under $prefix"; exit 1; }
done

# No hint from the environment: the copy must find its data and its module beside itself.
unset KICKLAB_DATA_DIR KICKLAB_MEDIA_MODULE
cd "$scratch"
"$prefix/bin/replay" decide --pose -1,0,0 --ball 0,0 --json > decide.json
grep -q '"best_action"' decide.json || { echo "FAIL: decide printed: $(cat decide.json)"; exit 1; }
"$prefix/bin/replay" demo --out demo --minutes 0.1 --size 160x90 --home rc15 > demo.txt 2>&1 ||
  { echo "FAIL: demo: $(cat demo.txt)"; exit 1; }
ls demo/*/videos/*.mp4 demo/*/gc_logs/* demo/*/game_logs/*/game.log > /dev/null
echo "installed copy under $prefix: decide and demo work"
