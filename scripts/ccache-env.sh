# Sourced by the build scripts: sets `launcher` to the CMake arguments that
# compile through ccache when it is installed (empty otherwise). Paths are
# hashed relative to the checkout (and not its folder name), so builds of
# another clone of the same sources hit the cache.
launcher=()
if command -v ccache > /dev/null; then
  export CCACHE_BASEDIR=$PWD CCACHE_NOHASHDIR=true
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
