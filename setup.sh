#!/usr/bin/env bash
# GaitLab set-up on Debian 12, as root:
#   bash setup.sh run    install what is missing, build, start the GUI (PLM, transition, running)
#   bash setup.sh test   install what is missing, build, run the whole test suite
set -euo pipefail
cd "$(dirname "$0")"

packages=(build-essential cmake ninja-build pkg-config
          qt6-base-dev qt6-charts-dev qt6-svg-dev libgl-dev
          libeigen3-dev libbox2d-dev libgtest-dev libbenchmark-dev
          xvfb xauth clang libclang-rt-14-dev clang-format time
          desktop-file-utils appstream dpkg-dev man-db libgif-dev)

install_missing() {
    local missing=()
    for p in "${packages[@]}"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    if [ ${#missing[@]} -gt 0 ]; then
        echo "setup: installing ${missing[*]}"
        apt-get update -qq
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}"
    fi
}

build() {
    local dir=$1; shift
    cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
    cmake --build "$dir" -j "$(nproc)"
}

case "${1:-}" in
run)
    install_missing
    build build
    exec ./build/app/gaitlab --method plm --dphi transition --run
    ;;
test)
    # Stages: the release build and its tests, then the same suite under AddressSanitizer +
    # UndefinedBehaviorSanitizer (build-asan/), then the libFuzzer targets built with clang
    # (build-fuzz/) run for a fixed number of executions. A failing stage ends the output with
    # its ctest summary; on success the release suite's summary closes the output.
    # GAITLAB_QUICK=1 runs only the first stage.
    install_missing
    export QT_QPA_PLATFORM=offscreen
    export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:detect_stack_use_after_return=1
    export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
    timings=()
    start=$SECONDS
    build build
    timings+=("release build $((SECONDS - start)) s")
    start=$SECONDS
    ctest --test-dir build --output-on-failure -j "$(nproc)" 2>&1 | tee build/ctest.log
    [ "${PIPESTATUS[0]}" -eq 0 ] || exit 1
    timings+=("release ctest $((SECONDS - start)) s")
    if [ "${GAITLAB_QUICK:-0}" != 1 ]; then
        stage() { # name log command...: quiet unless it fails
            local name=$1 log=$2; shift 2
            local begin=$SECONDS
            echo "setup: $name"
            if ! "$@" >"$log" 2>&1; then
                tail -n 60 "$log"
                echo "setup: $name failed (log: $log)"
                exit 1
            fi
            timings+=("$name $((SECONDS - begin)) s")
        }
        # -g1: line tables and function names, what a symbolised sanitizer report needs,
        # without the tracking of variable locations that full -g spends most of the
        # vectorised kernels' compile time on. The benchmarks never run here: not built.
        # gold (binutils) links the hundred instrumented test programs in 60 % of the time.
        # No AVX2 kernels: the same source as the portable ones, which both sanitizers check
        # here (the release stage compares all paths bit for bit).
        stage "sanitizer build" build/asan-build.log \
            build build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGAITLAB_SANITIZE=ON \
                -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" -DGAITLAB_BUILD_BENCH=OFF \
                -DCMAKE_EXE_LINKER_FLAGS=-fuse-ld=gold -DGAITLAB_AVX2_KERNELS=OFF
        # The style check and the packaging tests run no instrumented code: the release stage
        # has run them.
        stage "sanitizer ctest" build/asan-ctest.log \
            ctest --test-dir build-asan --output-on-failure -j "$(nproc)" -LE "^(style|install)$"
        stage "fuzz build" build/fuzz-build.log \
            env CC=clang CXX=clang++ bash -c 'cmake -S . -B build-fuzz -G Ninja \
                -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
                -DGAITLAB_FUZZ=ON -DGAITLAB_SANITIZE=ON -DGAITLAB_BUILD_GUI=OFF \
                && cmake --build build-fuzz -j "$(nproc)" \
                --target fuzz_sessionfile fuzz_cliarguments'
        stage "fuzz runs" build/fuzz-ctest.log \
            ctest --test-dir build-fuzz -L fuzz --output-on-failure -j "$(nproc)"
    fi
    echo "setup: stage timings: $(IFS=,; echo "${timings[*]}" | sed 's/,/, /g')"
    # The release suite's summary, last, for CI.
    sed -n '/tests passed/,$p' build/ctest.log
    ;;
*)
    echo "usage: bash setup.sh run|test" >&2
    exit 2
    ;;
esac
