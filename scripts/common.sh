# Sourced by the scripts in scripts/ (not run): the compiler cache and the stage markers.
#
# ccache (installed by scripts/setup.sh): the editable install (build/<wheel tag>), the
# Release test build (build/cpp), the wheel (build/wheel) and the add_subdirectory consumer
# test compile the same sources with the same flags, so only the first of them compiles;
# the others take the objects from the cache. CMake reads CMAKE_CXX_COMPILER_LAUNCHER from
# the environment when it configures a build folder for the first time, and so does the
# CMake run of scikit-build-core under pip. The cache lives in build/ccache: a fresh clone
# starts with an empty one (rm -rf build/ clears it with everything else).
# use_ccache: called here and again by scripts/setup.sh once it has installed ccache.
use_ccache() {
  if command -v ccache >/dev/null 2>&1; then
    export CMAKE_CXX_COMPILER_LAUNCHER=ccache
    # The same compiler driver everywhere: scikit-build-core sets CXX to the interpreter's
    # (sysconfig's CXX, g++) unless CXX is set, where plain CMake would pick c++, and ccache
    # counts the driver's name into its hash. The same GCC either way.
    export CXX="${CXX:-g++}"
    export CCACHE_DIR="${CCACHE_DIR:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/build/ccache}"
    # The sanitizer build has debug info (-g), for which ccache would also hash the build
    # folder; not hashing it lets the add_subdirectory consumer of build/asan reuse its objects
    # (the debug info then may name the other folder as the compile directory; the file names
    # in it are absolute, so sanitizer reports still name the right source lines).
    export CCACHE_NOHASHDIR=1
  fi
}
use_ccache

# stage NAME: a time-stamped marker on stderr, with the seconds the previous stage of the
# same script took, in wall-clock time and in CPU time (user + system of the programs it ran
# and waited for: what the stage costs whatever else shares the machine), so that a CI log
# tells where its time went.
_stage_name=""
_stage_start=$SECONDS
_stage_cpu=0
# _cpu_seconds: the CPU seconds of this shell's finished (waited-for) children, their own
# children included, into _cpu: fields 16 and 17 of /proc/PID/stat (cutime, cstime, in clock
# ticks) of this very shell ($BASHPID, not $$, which a subshell inherits).
_cpu_seconds() {
  local -a stat
  read -ra stat </proc/$BASHPID/stat
  _cpu=$(( (stat[15] + stat[16]) / $(getconf CLK_TCK) ))
}
stage() {
  local now=$SECONDS _cpu
  _cpu_seconds
  if [ -n "$_stage_name" ]; then
    echo "== [$(date -u +%H:%M:%S)] done: $_stage_name ($((now - _stage_start)) s, CPU $((_cpu - _stage_cpu)) s)" >&2
  fi
  _stage_name="$*"
  _stage_start=$now
  _stage_cpu=$_cpu
  if [ -n "$_stage_name" ]; then
    echo "== [$(date -u +%H:%M:%S)] $_stage_name" >&2
  fi
}
