# TetVolume: the two commands users run are `make demo` and `make test`.
# Each does all set-up itself (Debian packages, .venv, configure, build).
JOBS      ?= $(shell nproc)
BUILD     ?= build
VENV      := .venv
PY        := $(CURDIR)/$(VENV)/bin/python
XVFB      := xvfb-run -a -s '-screen 0 1280x1024x24 -noreset'
export MESA_SHADER_CACHE_DIR := $(CURDIR)/$(BUILD)/mesa-shader-cache
# ccache, where installed, speeds up rebuilds in several work trees.
LAUNCHER := $(if $(shell command -v ccache),-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
export CCACHE_BASEDIR := $(CURDIR)
export MPLCONFIGDIR          := $(CURDIR)/$(BUILD)/mplconfig

.PHONY: all setup configure build demo test bench test-sanitize fuzz clean paraview test-paraview

all: build

setup:
	@bash scripts/setup.sh

configure: setup
	@mkdir -p $(BUILD) $(MESA_SHADER_CACHE_DIR) $(MPLCONFIGDIR)
	@test -f $(BUILD)/build.ninja || cmake -S . -B $(BUILD) -G Ninja \
	  -DCMAKE_BUILD_TYPE=Release $(LAUNCHER) \
	  -DPython3_EXECUTABLE=/usr/bin/python3 \
	  -DTETVOLUME_PYTHON_EXECUTABLE=$(PY) \
	  -DCMAKE_INSTALL_PREFIX=$(CURDIR)/$(BUILD)/install

build: configure
	@cmake --build $(BUILD) -j $(JOBS)
	@bash scripts/link-venv.sh $(BUILD)

demo: build
	@$(PY) -m tetvolume demo --data Data --out out

# The suite under Xvfb (VTK's X window), then the offscreen entries with
# DISPLAY unset and no X server (vtkTetHeadlessRenderWindow: OSMesa, EGL),
# then the ParaView plugin's tests; every part runs, any failure fails.
test: build
	@cd $(BUILD) && x=0; $(XVFB) ctest --output-on-failure -j 1 -LE offscreen || x=1; \
	  env -u DISPLAY ctest --output-on-failure -j 1 -L offscreen || x=1; \
	  $(MAKE) -C $(CURDIR) --no-print-directory test-paraview || x=1; exit $$x

# The ParaView plugin (ParaView/), built against ParaView 5.11's own VTK 9.2
# into build-paraview/build; scripts/setup-paraview.sh installs ParaView and
# writes build-paraview/pv-run, which runs ParaView's tools with its Python
# half in place (see there).  The tests need the 9.1 build's Python for the
# exact reference, hence `build` first.
PV_BUILD := build-paraview
paraview: build
	@bash scripts/setup-paraview.sh $(PV_BUILD)
	@test -f $(PV_BUILD)/build/build.ninja || $(PV_BUILD)/pv-run cmake -S ParaView \
	  -B $(PV_BUILD)/build -G Ninja -DCMAKE_BUILD_TYPE=Release $(LAUNCHER) \
	  -DPython3_EXECUTABLE=/usr/bin/python3 -DTETVOLUME_TEST_PYTHON=$(PY) \
	  -DTETVOLUME_DATA_DIR=$(CURDIR)/Data
	@$(PV_BUILD)/pv-run cmake --build $(PV_BUILD)/build -j $(JOBS)

# Each test starts its own Xvfb servers (run_case.py), so no xvfb-run here.
test-paraview: paraview
	@cd $(PV_BUILD)/build && ctest --output-on-failure -j 1

# The benchmarks, then the full random camera sweep (both mappers against
# the exact reference, 600 scenes over the six meshes; table and worst
# scenes in out/bench/sweep.txt, see docs/BENCHMARKS.md).
bench: build
	@$(XVFB) $(PY) -m tetvolume bench --data Data --out out/bench
	@mkdir -p out/bench
	@$(XVFB) $(PY) -m tetvolume sweep --data Data --seed 1 --count 600 --worst 20 --quiet \
	  | tee out/bench/sweep.txt

# The C++ suite with AddressSanitizer and UndefinedBehaviorSanitizer.  Leaks
# are checked on the tests that use no GL; the GL tests run with leak
# detection off, because Mesa's DRI driver is unloaded before LeakSanitizer
# reads the stacks, so its leaks cannot be told from ours by module (the
# suppressions for what can be told apart are in Testing/sanitizer/lsan.supp).
# Memory errors and undefined behaviour are checked everywhere.
# SANITIZE_TESTS narrows the GL tests (e.g. SANITIZE_TESTS='-E Accuracy').
SANITIZE_BUILD := build-sanitize
SANITIZE_TESTS ?=
SANITIZE_ENV := UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  LSAN_OPTIONS=suppressions=$(CURDIR)/Testing/sanitizer/lsan.supp:print_suppressions=0
test-sanitize: setup
	@mkdir -p $(SANITIZE_BUILD) $(MESA_SHADER_CACHE_DIR)
	@test -f $(SANITIZE_BUILD)/build.ninja || cmake -S . -B $(SANITIZE_BUILD) -G Ninja \
	  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTETVOLUME_SANITIZE='address;undefined' \
	  -DTETVOLUME_WRAP_PYTHON=OFF -DPython3_EXECUTABLE=/usr/bin/python3
	@cmake --build $(SANITIZE_BUILD) -j $(JOBS) --target TetVolumeCxxTests TetVolumeFuzzReplay
	@cd $(SANITIZE_BUILD) && $(SANITIZE_ENV) ASAN_OPTIONS=detect_leaks=1:halt_on_error=1 \
	  $(XVFB) ctest --output-on-failure -L cxx -LE 'fuzz|gl' -E 'Install'
	@cd $(SANITIZE_BUILD) && $(SANITIZE_ENV) ASAN_OPTIONS=detect_leaks=0:halt_on_error=1 \
	  $(XVFB) ctest --output-on-failure -L gl $(SANITIZE_TESTS)

# A folder and .tar.gz (at most 60 MiB) that runs the C++ benchmark on a GPU
# machine with no VTK and no display: out/tetvolume-gpu-bundle, see
# Benchmarks/bundle-README.md.
.PHONY: gpu-bundle
gpu-bundle: build
	@bash scripts/gpu-bundle.sh $(BUILD) out

fuzz: build
	@bash Testing/Fuzz/run-fuzzer.sh $(CURDIR)/$(BUILD)/fuzz 200000

clean:
	rm -rf $(BUILD) $(SANITIZE_BUILD) $(PV_BUILD) out
