# Shared by scripts/demo and scripts/test: repository root, job count, configure+build helper.
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="$(nproc 2>/dev/null || echo 2)"
# ccache hits across clones of the repository (CI builds a fresh clone each time).
export CCACHE_BASEDIR="$root"
# Debug info then names paths relative to the build folder; needed for hits across folders.
export CCACHE_NOHASHDIR=1

# The processes a test run or a demo may start and must stop again (sorted pids).
kicklab_survivors() { pgrep -x 'Xvfb|kicklab|openbox|postgres' 2>/dev/null | sort; }

# kicklab_leftovers "<pids before>": the pids of those processes started since then and still
# running, space-separated; empty when none.
kicklab_leftovers() {
  sleep 1
  comm -13 <(echo "$1") <(kicklab_survivors) | tr '\n' ' ' | sed 's/ *$//'
}

# kicklab_configure <build-dir> [cmake -D options...]: configures (options persist in the cache).
kicklab_configure() {
  local dir="$1"; shift
  cmake -S "$root" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null
}

# kicklab_build <build-dir> [cmake -D options...]: configures and builds everything.
kicklab_build() {
  kicklab_configure "$@"
  cmake --build "$1" -j "$jobs"
}
