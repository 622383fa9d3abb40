# The two set-up commands of the README: `make run` and `make test`.
PRESET ?= default
BUILD_DIR := $(if $(filter default,$(PRESET)),build,build-$(PRESET))

.PHONY: run test deps configure build bench bench-check package clean

# The clinician application on the digital twin (genu --help for its options). Without a display it
# says how to start it; `genu-cli demo` is the headless tour.
run: build
	@if [ -n "$$DISPLAY$$WAYLAND_DISPLAY" ]; then \
		./$(BUILD_DIR)/app/genu; \
	else \
		echo "make run: no display (neither DISPLAY nor WAYLAND_DISPLAY is set) for the clinician application."; \
		echo "  On a desktop session:  ./$(BUILD_DIR)/app/genu"; \
		echo "  Over SSH:              ssh -X host, then ./$(BUILD_DIR)/app/genu"; \
		echo "  Pictures of every page: ./packaging/screenshots.sh DIR"; \
		echo "  The headless tour:     ./$(BUILD_DIR)/app/genu-cli demo"; \
	fi

test: build
	ctest --preset $(PRESET)

deps:
	./packaging/install-deps.sh

configure: deps
	cmake --preset $(PRESET)

build: configure
	cmake --build --preset $(PRESET)

bench: build
	./$(BUILD_DIR)/tests/bench/genu-bench

# genu-bench against its targets (tests/bench/targets.json, docs/performance.md): each ratio of a
# figure to its same-run baseline beside its target; exit 1 when a target is missed, 2 when a
# benchmark or counter is missing. Several minutes; not part of `make test` (machines are noisy).
# BENCH_CHECK_ARGS passes options on, e.g. BENCH_CHECK_ARGS='--filter=Wls --repetitions=3'.
bench-check: build
	python3 tests/bench/bench_check.py --bench ./$(BUILD_DIR)/tests/bench/genu-bench $(BENCH_CHECK_ARGS)

# The Debian package, from this build tree: $(BUILD_DIR)/genu_<version>_<arch>.deb (packaging/cpack.cmake).
package: build
	cmake --build --preset $(PRESET) --target package

clean:
	rm -rf $(BUILD_DIR)
