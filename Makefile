# The commands of the README. Each installs what is missing first (scripts/install-deps.sh).
BUILD ?= build
SANITIZE_BUILD ?= build-sanitize
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
JOBS ?= $(shell nproc)
XVFB := xvfb-run -a -s "-screen 0 1280x1024x24"
CONFIGURE := cmake -G Ninja -DCMAKE_BUILD_TYPE=Release

.PHONY: all deps build sanitize-build run test fuzz bench gallery format clean

all: build

deps:
	@./scripts/install-deps.sh

build: deps
	@$(CONFIGURE) -S . -B $(BUILD) >/dev/null
	@cmake --build $(BUILD) -j $(JOBS)

# The same tests, built with AddressSanitizer and UndefinedBehaviorSanitizer.
sanitize-build: deps
	@cmake -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DIGSTUDIO_SANITIZE=ON \
		-S . -B $(SANITIZE_BUILD) >/dev/null
	@cmake --build $(SANITIZE_BUILD) -j $(JOBS)

# Opens the viewer on its default scene (needs a display: see the README).
run: build
	./$(BUILD)/src/app/igstudio

# Every test: core, scene, render (off-screen EGL), the command line and the window (under a
# virtual X server); then each fuzz target for FUZZ_SECONDS.
test: build
	$(XVFB) ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)
	./scripts/fuzz.sh $(FUZZ_SECONDS) $(FUZZ_BUILD)

# The libFuzzer targets alone (clang, ASan + UBSan), FUZZ_SECONDS each.
fuzz: deps
	./scripts/fuzz.sh $(FUZZ_SECONDS) $(FUZZ_BUILD)

bench: deps
	@$(CONFIGURE) -DIGSTUDIO_BUILD_BENCH=ON -S . -B $(BUILD) >/dev/null
	@cmake --build $(BUILD) -j $(JOBS)
	./scripts/run-benchmarks.sh $(BUILD)

gallery: build
	./scripts/make-gallery.sh $(BUILD)/src/app/igstudio docs/gallery

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf $(BUILD) $(SANITIZE_BUILD) $(FUZZ_BUILD)
