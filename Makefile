# Thin wrapper over CMake + Ninja. `make demo` and `make test` do all the set-up themselves.
BUILD ?= build
JOBS ?= 2
# The sanitizer and fuzz builds live in directories of their own (README.md, "Tests").
SANITIZE_BUILD ?= build-sanitize
# sanitize-all: the statistical and image tests take 1100 of its 1900 s (CPU) and run at full
# size in `make test`; `make sanitize-all SANITIZE_CTEST_ARGS=` runs them under it too.
SANITIZE_CTEST_ARGS ?= -LE "statistical|image"
SANITIZE_TARGETS ?= test_math test_image test_geometry test_scene
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60

.PHONY: all deps configure build demo test sanitize-configure sanitize sanitize-all fuzz bench format clean

all: build

deps:
	scripts/install-deps

configure: deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release

build: configure
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	$(BUILD)/lumis demo --output-dir out
	$(BUILD)/lumis figures --size small -o out/figures

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

SANITIZE_ENV = ASAN_OPTIONS=allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1

sanitize-configure: deps
	cmake -S . -B $(SANITIZE_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release -DLUMIS_SANITIZE=ON

# CI's pass: the test suites of the layers that read files (scene files, meshes, images, spectra)
# built with AddressSanitizer and UndefinedBehaviorSanitizer (g++), run whole. The whole suite
# under them (sanitize-all) takes some 45 CPU-minutes on top of `make test`, beyond CI's budget.
sanitize: sanitize-configure
	cmake --build $(SANITIZE_BUILD) -j $(JOBS) --target $(SANITIZE_TARGETS)
	for t in $(SANITIZE_TARGETS); do $(SANITIZE_ENV) $(SANITIZE_BUILD)/tests/$$t || exit 1; done

# The whole test suite under the sanitizers.
sanitize-all: sanitize-configure
	cmake --build $(SANITIZE_BUILD) -j $(JOBS)
	cd $(SANITIZE_BUILD) && $(SANITIZE_ENV) ctest --output-on-failure -j $(JOBS) $(SANITIZE_CTEST_ARGS)

# Each libFuzzer target for FUZZ_SECONDS (clang, -fsanitize=fuzzer,address,undefined).
fuzz: deps
	cmake -S . -B $(FUZZ_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ \
	  -DLUMIS_FUZZ=ON
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target pbrt_parser_fuzz ply_reader_fuzz
	scripts/fuzz $(FUZZ_BUILD) $(FUZZ_SECONDS)

bench: build
	$(BUILD)/lumis bench builtin:veach-mis
	@if [ -x $(BUILD)/bench/lumis_bench_kernels ]; then $(BUILD)/bench/lumis_bench_kernels; fi

format:
	clang-format -i $$(git ls-files '*.h' '*.cpp')

clean:
	rm -rf $(BUILD) $(SANITIZE_BUILD) $(FUZZ_BUILD)
