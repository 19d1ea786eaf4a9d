# Thin wrapper over CMake + Ninja. `make demo` and `make test` do all the set-up themselves.
BUILD ?= build
JOBS ?= 2

.PHONY: all deps configure build demo test bench format clean

all: build

deps:
	scripts/install-deps

configure: deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release

build: configure
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	$(BUILD)/lumis demo --output-dir out

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	$(BUILD)/lumis bench builtin:veach-mis
	@if [ -x $(BUILD)/bench/lumis_bench_kernels ]; then $(BUILD)/bench/lumis_bench_kernels; fi

format:
	clang-format -i $$(git ls-files '*.h' '*.cpp')

clean:
	rm -rf $(BUILD)
