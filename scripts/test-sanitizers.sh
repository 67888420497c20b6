#!/usr/bin/env bash
# The test suite under the sanitizers (GCC, RelWithDebInfo):
#   asan  build-asan/: the whole project with AddressSanitizer + UndefinedBehaviorSanitizer
#         (LeakSanitizer on), every test;
#   tsan  build-tsan/: ThreadSanitizer, the test executables that hold the tests that run
#         threads (TSAN_PATTERNS below: oneTBB builders, build and load jobs, the ray-trace job,
#         BHH15 parallel, the streaming preview, Ctrl-C), and those tests.
#   scripts/test-sanitizers.sh [asan] [tsan]      (default: both; JOBS=N build and test jobs)
# Suppressions (tests/sanitizers/) cover third-party code only; a finding in the project's code
# fails the run. Exit status: non-zero when a build or a test failed.
set -euo pipefail
cd "$(dirname "$0")/.."
SUITES=("$@")
[ ${#SUITES[@]} -gt 0 ] || SUITES=(asan tsan)
JOBS=${JOBS:-$(nproc)}
SUPP=$PWD/tests/sanitizers

# The tests that use threads: parallel builders (oneTBB: BVH, kd-tree, grid, LBVH, BHH13/BHH15
# parallel), the stop requests of builds and renders, the explorer's build and load jobs, the
# ray-trace job, the streaming preview (in the explorer, under Xvfb), the thread-count-independent
# bench, the SIMD brute force (oneTBB) and the CLI's Ctrl-C watcher thread (CliInterrupt).
TSAN_PATTERNS=(
    'BvhBuild\.(ParallelBuildEqualsSequentialBuild|StopRequestCancelsTheBuild)$'
    'GridBuild\.(ParallelAndSequentialBuildsAreIdentical|EmptySceneAndStoppedJob)$'
    'KdBuild\.(ParallelAndSequentialBuildsAreIdentical|ProgressAndStop)$'
    'Lbvh\.(MaxDepthAndExecutorsGiveTheSameLimits|StoppedJobGivesAnEmptyTree)$'
    'IncrementalBuild\.(ParallelVariantValidAndCloseToSequential|StreamingTree)'
    'InsertionOptParallel\.' 'RaytraceJob\.' 'RendererTest\.StopRequestEndsRenderEarly$'
    'BuildController\.' 'ExplorerLoad\.' 'StructureListKinds\.StoppedBuildIsEmpty$'
    'CliViewIncremental\.TheStreamingPreviewRendersThePartialTree$'
    'CliBench\.ResultsDoNotDependOnTheThreadCount$' 'BruteForceBatch\.' 'CliInterrupt\.'
    'BuildersOnScene\..*procedural'
)
TSAN_TESTS=$(IFS='|'; echo "${TSAN_PATTERNS[*]}")
# The test executables holding them (and the accelscope binary the CLI tests run).
TSAN_TARGETS=(accelscope core_tests render_tests explorer_tests app_tests)

LAUNCHER=()
command -v ccache >/dev/null && LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

build() {  # DIR SANITIZERS FLAGS [TARGET...]
    local dir=$1 san=$2 flags=$3
    shift 3
    cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DACCELSCOPE_SANITIZE="$san" \
        ${TBB_DIR:+-DTBB_DIR="$TBB_DIR"} \
        -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$flags -DNDEBUG" "${LAUNCHER[@]}" >/dev/null
    if [ $# -gt 0 ]; then
        cmake --build "$dir" -j "$JOBS" --target "$@"
    else
        cmake --build "$dir" -j "$JOBS"
    fi
}

# oneTBB built with ThreadSanitizer, from Debian's own source package of the installed version
# (deb.debian.org, checksums from its Sources index), into build-tsan/onetbb/. Debian's libtbb is
# not instrumented: TSan cannot see the synchronisation inside its scheduler, so every hand-over
# of work between its threads read as a race (1,054 reports, BruteForceBatch's included).
tsan_onetbb() {
    local root=$PWD/build-tsan/onetbb ver base src
    [ -f "$root/inst/lib/cmake/TBB/TBBConfig.cmake" ] && return 0
    ver=$(dpkg-query -W -f='${Version}' libtbb-dev)
    base=http://deb.debian.org/debian/pool/main/o/onetbb
    mkdir -p "$root" && rm -rf "$root/src" && mkdir "$root/src"
    curl -fsS http://deb.debian.org/debian/dists/bookworm/main/source/Sources.xz | xz -d |
        awk -v v="$ver" '/^Package: /{p=($2=="onetbb")} p&&/^Version: /{ok=($2==v)}
            p&&ok&&/^Checksums-Sha256:/{c=1;next} c&&/^ /{print $1"  "$3;next} {c=0}' |
        grep -E 'orig|debian' >"$root/SHA256SUMS"
    [ -s "$root/SHA256SUMS" ] || { echo "no onetbb $ver in Debian's Sources index" >&2; return 1; }
    (cd "$root" && for f in $(awk '{print $2}' SHA256SUMS); do curl -fsSO "$base/$f"; done &&
        sha256sum -c --quiet SHA256SUMS)
    tar -C "$root/src" -xf "$root"/onetbb_*.orig.tar.xz
    tar -C "$root/src" -xf "$root"/onetbb_*.debian.tar.xz
    src=$(echo "$root"/src/oneTBB-*)
    while read -r patch; do
        patch -d "$src" -p1 -s <"$root/src/debian/patches/$patch"
    done < <(grep -v '^#' "$root/src/debian/patches/series")
    cmake -S "$src" -B "$root/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTBB_SANITIZE=thread \
        -DTBB_TEST=OFF -DTBB_EXAMPLES=OFF -DTBBMALLOC_BUILD=OFF -DTBB_STRICT=OFF \
        -DCMAKE_INSTALL_PREFIX="$root/inst" >/dev/null
    cmake --build "$root/build" -j "$JOBS" >/dev/null && cmake --install "$root/build" >/dev/null
}

status=0
for s in "${SUITES[@]}"; do
    start=$SECONDS
    case $s in
        asan)
            build build-asan address,undefined "-O2 -g"
            built=$SECONDS
            # The GL driver (Mesa's llvmpipe, dlopen()ed by EGL/GLX) is preloaded so that it is
            # never unloaded: unloaded at eglTerminate, it left 112 bytes in 2 calloc blocks that
            # only its globals pointed to, reported as leaks from an unknown module with no frame
            # to suppress by (42 GL tests failed on it). Kept mapped, its globals keep them
            # reachable and LeakSanitizer still checks everything else. The ASan runtime must
            # come first in the preload list.
            preload=()
            dri=/usr/lib/$(gcc -print-multiarch)/dri/swrast_dri.so
            [ -f "$dri" ] && preload=(LD_PRELOAD="$(gcc -print-file-name=libasan.so) $dri")
            env "${preload[@]}" ASAN_OPTIONS=detect_leaks=1:strict_init_order=1 \
                LSAN_OPTIONS=suppressions=$SUPP/lsan.supp:print_suppressions=0 \
                UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
                ctest --test-dir build-asan --output-on-failure -j "$JOBS" --timeout 1800 ||
                status=1
            ;;
        tsan)
            # -O1, as ThreadSanitizer's documentation advises; -g1 keeps the line tables.
            tsan_onetbb
            TBB_DIR=$PWD/build-tsan/onetbb/inst/lib/cmake/TBB \
                build build-tsan thread "-O1 -g1" "${TSAN_TARGETS[@]}"
            built=$SECONDS
            # A renamed or removed test would drop out of the run silently: every pattern must
            # still name at least one test.
            for pat in "${TSAN_PATTERNS[@]}"; do
                if ctest --test-dir build-tsan -N -R "$pat" | grep -q "Total Tests: 0"; then
                    echo "test-sanitizers.sh: no test matches '$pat' (renamed?)" >&2
                    status=1
                fi
            done
            TSAN_OPTIONS=suppressions=$SUPP/tsan.supp:second_deadlock_stack=1:history_size=4 \
                ctest --test-dir build-tsan --output-on-failure -j "$JOBS" --timeout 1800 \
                -R "$TSAN_TESTS" || status=1
            ;;
        *)
            echo "test-sanitizers.sh: unknown suite '$s' (asan, tsan)" >&2
            exit 2
            ;;
    esac
    echo "== $s: build $((built - start)) s, tests $((SECONDS - built)) s"
done
exit $status
