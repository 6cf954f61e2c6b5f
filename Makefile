# The commands of the README. Each installs what is missing first (scripts/install-deps.sh).
BUILD ?= build
SANITIZE_BUILD ?= build-sanitize
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
JOBS ?= $(shell nproc)
XVFB := xvfb-run -a -s "-screen 0 1280x1024x24"
CONFIGURE := cmake -G Ninja -DCMAKE_BUILD_TYPE=Release

# The sanitizer run: every report fails the test. Mesa's llvmpipe driver is preloaded so that it
# is never unloaded: after a dlclose LeakSanitizer can no longer see what the driver still
# holds, and reports it as leaked. Leaks inside other libraries (not ours) are suppressed in
# tests/sanitizers/lsan.supp, one line and one reason each.
# intercept_tls_get_addr=0: GCC 12's runtime takes a dynamic TLS block that happens to start 16
# bytes into a page for a pre-2.25 glibc header and reads a bogus range from it, and the leak
# check at exit dies ("Tracer caught signal 11") with no report (google/sanitizers#1322). It hit
# one render of one test in four of four runs. Leaks are still reported (sanitizer_reports_a_leak).
SANITIZER_ENV := LD_PRELOAD=/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so \
	ASAN_OPTIONS=detect_leaks=1:verify_asan_link_order=0:intercept_tls_get_addr=0 \
	LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitizers/lsan.supp:print_suppressions=0 \
	UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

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

# Every test: each fuzz target for FUZZ_SECONDS; the whole suite under ASan + UBSan; then the
# whole suite of the Release build: core, scene, render (off-screen EGL), the command line and
# the window (under a virtual X server), whose CTest summary line ends the output.
# Each phase but the last says how long it took (docs/performance.md has the times).
test: deps
	@./scripts/timed.sh "the Release build" $(MAKE) --no-print-directory build
	@./scripts/timed.sh "the sanitizer build" $(MAKE) --no-print-directory sanitize-build
	@./scripts/timed.sh "fuzzing" ./scripts/fuzz.sh $(FUZZ_SECONDS) $(FUZZ_BUILD)
	@./scripts/timed.sh "the sanitizer suite" $(XVFB) env $(SANITIZER_ENV) \
		ctest --test-dir $(SANITIZE_BUILD) --output-on-failure -j $(JOBS)
	$(XVFB) ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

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
