# Shared by scripts/demo and scripts/test: repository root, job count, configure+build helper.
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="$(nproc 2>/dev/null || echo 2)"
# ccache hits across clones of the repository (CI builds a fresh clone each time).
export CCACHE_BASEDIR="$root"
# Debug info then names paths relative to the build folder; needed for hits across folders.
export CCACHE_NOHASHDIR=1

# The flags of build/: scripts/demo and scripts/test build it alike, so neither rebuilds what the
# other compiled.
kicklab_flags=(-DKICKLAB_WERROR=ON)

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
