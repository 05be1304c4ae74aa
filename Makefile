# Motor's front door. Every target first runs `setup`, which installs missing Debian
# packages and is a quick no-op when everything is there.

# Build types live in CMakePresets.json (release, asan, fuzz, coverage), each with its folder.
# BUILD=dir (and ASAN_BUILD, FUZZ_BUILD) configures the same preset into another folder; cmake
# --build --preset knows only the preset's own folder, so another one is named instead.
BUILD      ?= build
ASAN_BUILD ?= build-asan
FUZZ_BUILD ?= build-fuzz
COVERAGE_BUILD ?= build-coverage
on_preset   = $(if $(filter $(2),$(3)),--preset $(1),$(3))
RELEASE_ON  = $(call on_preset,release,build,$(BUILD))
ASAN_ON     = $(call on_preset,asan,build-asan,$(ASAN_BUILD))
FUZZ_ON     = $(call on_preset,fuzz,build-fuzz,$(FUZZ_BUILD))
COVERAGE_ON = $(call on_preset,coverage,build-coverage,$(COVERAGE_BUILD))
# ctest --preset reads the preset's own folder whatever --test-dir says, so in another folder
# ctest is given the folder and the preset's filter again.
RELEASE_TESTS = $(if $(filter build,$(BUILD)),--preset release,--test-dir $(BUILD) --output-on-failure -LE autograder)
ASAN_TESTS    = $(if $(filter build-asan,$(ASAN_BUILD)),--preset asan,--test-dir $(ASAN_BUILD) --output-on-failure -LE "slow|gl|autograder")
COVERAGE_TESTS = $(if $(filter build-coverage,$(COVERAGE_BUILD)),--preset coverage,--test-dir $(COVERAGE_BUILD) --output-on-failure -L graded)
FUZZ_SECONDS ?= 60
FUZZ_TARGETS := fuzz_obj fuzz_scene fuzz_texture
JOBS       ?= $(shell nproc)
# CMake's own make, run from here, would name every folder it enters and leaves.
MAKEFLAGS  += --no-print-directory
ARGS       ?=
CHAPTER    ?=
MATHJAX_DIR := /usr/share/javascript/mathjax

CHAPTERS := $(sort $(patsubst chapters/%/,%,$(wildcard chapters/[0-9][0-9]_*/)))
CHAPTER_TARGETS := $(foreach c,$(CHAPTERS),chapter-$(firstword $(subst _, ,$(c))))

.PHONY: setup configure run view test test-asan grade autograder starter starter-check mutants mistakes report report-results bench micro-bench fuzz coverage memcheck assets-large clean $(CHAPTER_TARGETS) help

help:
	@echo "make run          render the report's full scene (chapter 08) from the committed assets"
	@echo "make view         chapter 08 in a window (SDL2): keys 1 2 3 R B M S T, drag orbits, wheel zooms, P screenshot, Q quits (ARGS=... to pass options)"
	@echo "make chapter-NN   build chapter NN (Release) and run it with its defaults (ARGS=... to pass options)"
	@echo "make test         build everything and run every suite"
	@echo "make test-asan    the same with AddressSanitizer and UndefinedBehaviorSanitizer"
	@echo "make report       the HTML report (Doxygen) in $(BUILD)/report/html: chapters, figures, recorded results, reference"
	@echo "make report-results  run the benchmark again, record it in docs/results/, then make report"
	@echo "make grade        run the graded suites, print points per chapter, write $(BUILD)/grade/results.json (CHAPTER=04: one; SUBMISSION=dir: a student's tree)"
	@echo "make autograder   CHAPTER=04: a Gradescope autograder of that chapter, $(BUILD)/autograder/chapter-04.zip (docs/grading.md)"
	@echo "make starter      CHAPTER=04 DEST=dir (or FROM=04): a copy with the solutions replaced by stubs"
	@echo "make mistakes     the pictures of the classic mistakes, out/chapter-NN/mistake_*.png"
	@echo "make mutants      make each classic mistake of tests/mutants/ in a scratch copy; every one must fail its suite (CHAPTER=04: one)"
	@echo "make starter-check strip each chapter in turn in a copy and grade it as a student sees it (docs/grading.md)"
	@echo "make bench        run time against error: one CSV row per variant, and the plot (out/bench/)"
	@echo "make micro-bench  Google Benchmark of each pipeline stage on the bunny (Release)"
	@echo "make fuzz         libFuzzer on the OBJ, scene and PNG readers, FUZZ_SECONDS=60 each (clang, build-fuzz/)"
	@echo "make coverage     line coverage of common/course by the graded suites (gcov, build-coverage/)"
	@echo "make memcheck     valgrind's memcheck over the PNG corpus through the texture loader and a render"
	@echo "make assets-large the 69k and 1.1M-triangle bunnies in assets/large/ (downloads glmark2-data)"
	@echo "make setup        install missing Debian packages"
	@echo "make clean        remove build trees and outputs"

setup:
	@tools/setup.sh

configure: setup
	@test -f $(BUILD)/CMakeCache.txt || cmake --preset release -B $(BUILD) >/dev/null

$(CHAPTER_TARGETS): chapter-%: configure
	@cmake --build $(RELEASE_ON) -j$(JOBS) --target chapter-$*
	$(BUILD)/bin/chapter-$* $(ARGS)

run: chapter-08

# The window (chapter 08 --window). Configured again first: a build folder made before
# libsdl2-dev was installed would otherwise keep its stub that says "built without SDL2".
view: setup
	@cmake --preset release -B $(BUILD) >/dev/null
	@cmake --build $(RELEASE_ON) -j$(JOBS) --target chapter-08
	$(BUILD)/bin/chapter-08 --window $(ARGS)

# Every suite but the autograder's end-to-end test (minutes): ctest --preset autograder runs it.
test: configure
	cmake --build $(RELEASE_ON) -j$(JOBS)
	ctest $(RELEASE_TESTS) -j$(JOBS) $(CTEST_ARGS)

# The asan preset: Debug at -O1 -g1 with MOTOR_SANITIZE; its test preset leaves out label gl
# (Mesa's llvmpipe, whose own allocations LeakSanitizer reports) and sets the options below.
test-asan: setup
	@test -f $(ASAN_BUILD)/CMakeCache.txt || cmake --preset asan -B $(ASAN_BUILD) >/dev/null
	cmake --build $(ASAN_ON) -j$(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest $(ASAN_TESTS) -j$(JOBS) $(CTEST_ARGS)

# The graded suites (docs/grading.md). tools/grade.py builds each chapter's suite on its own
# (one that does not compile scores 0, the others still count) and grades this tree as it is.
# From the solution tree, SUBMISSION=dir grades a student's tree, each chapter with this
# tree's code for the other chapters, in a scratch folder under $(BUILD) (KEEP=1 keeps it).
grade: configure
	@python3 tools/grade.py --build $(BUILD) --jobs $(JOBS) $(if $(CHAPTER),--chapter $(CHAPTER)) \
	  $(if $(SUBMISSION),--submission $(SUBMISSION)) $(if $(KEEP),--keep)

# A Gradescope autograder of one chapter (tools/autograder/, docs/grading.md): this
# tree is the reference it holds, so a starter copy cannot make one.
autograder: setup
	@test -n "$(CHAPTER)" || { echo "usage: make autograder CHAPTER=04"; exit 1; }
	@python3 tools/autograder/make_zip.py --chapter $(CHAPTER) --out $(BUILD)/autograder/chapter-$(CHAPTER).zip

# The pictures of the classic mistakes, into out/chapter-NN/mistake_*.png (the chapters' pages):
# each mutant of tests/mutants/ that has a picture is made in make mutants' scratch tree, and
# its chapter's program run without and with it, so each picture is what the student would
# see. Nothing is redrawn when the last make mutants drew them from this very tree.
mistakes: setup
	@test -f tools/mutants.py || { echo "make mistakes: this is a starter copy, which has no catalogue of mistakes to draw (it would show the solution)"; exit 1; }
	@python3 tools/mutants.py pictures --work $(BUILD)/mutants --jobs $(JOBS)

# The mutants (tools/mutants.py, tests/mutants/chapter-NN.toml): each classic mistake is made
# in a scratch copy of this tree ($(BUILD)/mutants/src, its build beside it, incremental from
# one run to the next), and that chapter's suite must lose points for it.
mutants: setup
	@test -f tools/mutants.py || { echo "make mutants: this is a starter copy, which has no catalogue of mistakes (it would show the solution)"; exit 1; }
	@python3 tools/mutants.py run --work $(BUILD)/mutants --jobs $(JOBS) $(if $(CHAPTER),--chapter $(CHAPTER))

starter:
	@test -n "$(DEST)" -a -n "$(CHAPTER)$(FROM)" || { echo "usage: make starter CHAPTER=04 DEST=dir  (or FROM=04: chapter 04 and every later one)"; exit 1; }
	@python3 tools/make_starter.py copy --dest $(DEST) $(if $(FROM),--from $(FROM),--chapter $(CHAPTER))

starter-check: setup
	@python3 tools/make_starter.py check --work $(BUILD)/starter-check --build $(BUILD) --jobs $(JOBS) \
	  $(if $(CHAPTER),--chapters $(CHAPTER))

# The report needs the chapter programs only (they draw its figures) and shows the benchmark
# run recorded in docs/results/, so it needs no benchmark run: `make report-results` renews it.
# Fig. 7 is the window's screenshot (out/chapter-08/fig7_window.png, tools/fig7_window.py on a
# private Xvfb) when the machine can take it (exit 77: it cannot), and otherwise the command
# line: chapter-08 playing the report's keys, and what it printed. Every program output a text
# quotes (that command line too, the bad meshes' errors, the time tables) is captured here, by
# tools/report_outputs.sh, into $(REPORT_DIR)/include/ (Doxygen's EXAMPLE_PATH): never pasted.
REPORT_DIR = $(BUILD)/report

report: configure
	@test -d common/fast || { echo "make report: this is a starter copy: the report shows the fast and the reference renderer, which it leaves out; read each chapter's text in chapters/NN_name/README.md"; exit 1; }
	@tools/setup.sh --all
	cmake --build $(RELEASE_ON) -j$(JOBS) --target $(CHAPTER_TARGETS)
	@for c in $(CHAPTER_TARGETS); do echo "report: running $$c"; $(BUILD)/bin/$$c >/dev/null || exit 1; done
	@echo "report: the classic mistakes"; $(MAKE) --no-print-directory mistakes BUILD=$(BUILD)
	@echo "report: Fig. 7, the window"; python3 tools/fig7_window.py --program $(BUILD)/bin/chapter-08 \
	  --out out/chapter-08/fig7_window.png >/dev/null; rc=$$?; test $$rc -eq 0 -o $$rc -eq 77
	@echo "report: the program outputs the texts quote"; tools/report_outputs.sh $(BUILD) $(REPORT_DIR)/include
	@tools/report_results.sh docs/results $(REPORT_DIR)/include
	@{ cat $(REPORT_DIR)/Doxyfile; test ! -f out/chapter-08/fig7_window.png || echo "ENABLED_SECTIONS = fig7_window"; } \
	  | doxygen - || { cat $(REPORT_DIR)/warnings.log; echo "report: Doxygen failed (warnings above, in $(REPORT_DIR)/warnings.log)"; exit 1; }
	@# Formulas offline: the pages load MathJax 2 from html/mathjax (MATHJAX_RELPATH), a copy of
	@# the parts of Debian's libjs-mathjax they use (TeX in, HTML-CSS out with the TeX fonts).
	@rm -rf $(REPORT_DIR)/html/mathjax && mkdir -p $(REPORT_DIR)/html/mathjax
	@cd $(MATHJAX_DIR) && cp -RL --parents MathJax.js extensions jax/element jax/input/TeX \
	  jax/output/HTML-CSS fonts/HTML-CSS/TeX localization/en $(abspath $(REPORT_DIR))/html/mathjax/
	@echo "report: open $(abspath $(REPORT_DIR))/html/index.html"

report-results: configure
	@tools/setup.sh --all
	@cmake --build $(RELEASE_ON) -j$(JOBS) --target bench
	$(BUILD)/bin/bench $(ARGS)
	@tools/plot_bench.sh out/bench
	@tools/record_results.sh out/bench docs/results "build/bin/bench $(ARGS)"
	@$(MAKE) --no-print-directory report BUILD=$(BUILD)

bench: configure
	@tools/setup.sh --all
	@cmake --build $(RELEASE_ON) -j$(JOBS) --target bench
	$(BUILD)/bin/bench $(ARGS)
	@tools/plot_bench.sh out/bench

micro-bench: configure
	@cmake --build $(RELEASE_ON) -j$(JOBS) --target micro-bench || { echo "make micro-bench:" \
	  "the build failed (above); without libbenchmark-dev there is no target micro-bench (make setup)"; exit 1; }
	$(BUILD)/bin/micro-bench $(ARGS)

# The fuzzers (tests/fuzz/README.md): clang with libFuzzer, ASan and UBSan, in a build folder
# of their own. Each runs FUZZ_SECONDS from the committed seeds; what it adds to the corpus
# stays in $(FUZZ_BUILD)/corpus/, and a crash leaves its input in $(FUZZ_BUILD)/artifacts/.
fuzz:
	@tools/setup.sh --all
	@test -f $(FUZZ_BUILD)/CMakeCache.txt || cmake --preset fuzz -B $(FUZZ_BUILD) >/dev/null
	cmake --build $(FUZZ_ON) -j$(JOBS) --target $(FUZZ_TARGETS)
	@mkdir -p $(FUZZ_BUILD)/artifacts
	@for t in $(FUZZ_TARGETS); do \
	  mkdir -p $(FUZZ_BUILD)/corpus/$$t; \
	  echo "fuzz: $$t for $(FUZZ_SECONDS) s"; \
	  if ! $(FUZZ_BUILD)/bin/$$t $(FUZZ_BUILD)/corpus/$$t tests/fuzz/corpus/$$t \
	      -max_total_time=$(FUZZ_SECONDS) -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
	      -artifact_prefix=$(FUZZ_BUILD)/artifacts/$$t- >$(FUZZ_BUILD)/$$t.log 2>&1; then \
	    tail -n 60 $(FUZZ_BUILD)/$$t.log; echo "fuzz: $$t FAILED (input in $(FUZZ_BUILD)/artifacts/)"; exit 1; \
	  fi; \
	  grep -E "^stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)" $(FUZZ_BUILD)/$$t.log | sed "s/^/fuzz: $$t /"; \
	done
	@echo "fuzz: no crash, hang, leak or sanitizer report"

# Line coverage of common/course by the graded suites: the coverage preset (-O0 --coverage, in
# build-coverage/), its counts reset, the suites run, then gcov's lines (tools/coverage.py).
coverage: setup
	@test -f $(COVERAGE_BUILD)/CMakeCache.txt || cmake --preset coverage -B $(COVERAGE_BUILD) >/dev/null
	cmake --build $(COVERAGE_ON) -j$(JOBS) --target $(patsubst chapter-%,test-%,$(CHAPTER_TARGETS))
	@find $(COVERAGE_BUILD) -name "*.gcda" -delete
	@ctest $(COVERAGE_TESTS) -j$(JOBS) $(CTEST_ARGS); rc=$$?; \
	  python3 tools/coverage.py $(COVERAGE_BUILD) common/course && exit $$rc

# valgrind's memcheck over the fuzz regressions, which decode every PNG of the seeds and the
# regressions and render the cube with each (tests/fuzz/regression_test.cpp): a read of memory
# no one wrote, such as stb_image's unfilled palette (issue 16), fails it.
memcheck: configure
	@command -v valgrind >/dev/null || { echo "make memcheck needs valgrind (apt-get install valgrind)"; exit 1; }
	@cmake --build $(RELEASE_ON) -j$(JOBS) --target test-fuzz-regressions
	valgrind --tool=memcheck --error-exitcode=1 --track-origins=yes --quiet $(BUILD)/bin/test-fuzz-regressions --gtest_brief=1

assets-large: configure
	cmake --build $(RELEASE_ON) -j$(JOBS) --target subdivide
	tools/assets_large.sh $(BUILD)/bin/subdivide

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) $(FUZZ_BUILD) $(COVERAGE_BUILD) out
