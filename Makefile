# The two set-up commands of the README: `make run` and `make test`.
PRESET ?= default
BUILD_DIR := $(if $(filter default,$(PRESET)),build,build-$(PRESET))

.PHONY: run test deps configure build bench package clean

run: build
	./$(BUILD_DIR)/app/genu-cli demo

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

# The Debian package, from this build tree: $(BUILD_DIR)/genu_<version>_<arch>.deb (packaging/cpack.cmake).
package: build
	cmake --build --preset $(PRESET) --target package

clean:
	rm -rf $(BUILD_DIR)
