# Thin wrapper over CMake presets. `make demo` and `make test` do all the
# set-up they need on a fresh Debian 12 machine (as root, or with sudo).
PRESET ?= release
BUILD  := build/$(PRESET)
JOBS   ?= $(shell nproc)

.PHONY: all deps configure build demo test bench install deb format check-format clean

PREFIX ?= /usr/local
SOURCES := core sampling meshing solver pipeline io api include app python examples tests bench fuzz

all: build

deps:
	@bash scripts/install-deps.sh

$(BUILD)/build.ninja: CMakeLists.txt CMakePresets.json | deps
	cmake --preset $(PRESET)

configure: deps $(BUILD)/build.ninja

build: configure
	cmake --build --preset $(PRESET) -j $(JOBS)

demo: build
	@bash scripts/demo.sh $(BUILD)

test: build
	ctest --preset $(PRESET) -j $(JOBS)

bench: build
	$(BUILD)/bench/isolux_bench_kernel

# libisolux, its headers and CMake package, the program and the Python
# module under PREFIX (docs/api.md, docs/python.md).
install: build
	cmake --install $(BUILD) --prefix $(PREFIX)

# The Debian packages libisolux, libisolux-dev, isolux and python3-isolux
# in $(BUILD)/packages/.
deb: build
	cd $(BUILD) && cpack -G DEB

format:
	find $(SOURCES) -name '*.h' -o -name '*.cpp' | xargs -r clang-format -i

check-format:
	find $(SOURCES) -name '*.h' -o -name '*.cpp' | xargs -r clang-format --dry-run -Werror

clean:
	rm -rf build out
