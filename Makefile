# The two quick-start commands, and their sanitizer sibling. Each one first installs
# whatever Debian packages are missing, then configures and builds with CMake presets.
.PHONY: run test test-asan test-tsan deps build build-asan build-tsan build-fuzz clean

deps:
	./scripts/install-deps.sh

build: deps
	cmake --preset release
	cmake --build --preset release

build-asan: deps
	cmake --preset asan
	cmake --build --preset asan

# The thread tests (tests/threads) under ThreadSanitizer (docs/RELIABILITY.md).
build-tsan: deps
	cmake --preset tsan
	cmake --build --preset tsan

# The libFuzzer targets (clang; fuzz/run.sh TARGET runs one, docs/RELIABILITY.md).
build-fuzz: deps
	cmake --preset fuzz
	cmake --build --preset fuzz

# The main job on the embedded default scene: lattice planners against RRTConnect and PRM
# on the 30 hardest of the committed 2-link tasks, same checker, same resolution.
run: build
	./build/bin/mpm bench --tasks scenes/tasks/arm2_cfg_hard.json --first 30 \
	    --planners lattice-astar,lattice-wastar:weight=2,lattice-lazy-astar,rrtconnect,prm \
	    --time-limit 10 --out build/bench/default

test: build
	ctest --preset release

# Every test but the experiment scripts' quick runs and the package test (Python and CMake
# harnesses around code the other tests already run under the sanitizers): CI time.
test-asan: build-asan
	ctest --preset asan

test-tsan: build-tsan
	ctest --preset tsan

clean:
	rm -rf build build-asan
