# tracked_planner: every set-up step lives here, so a fresh Debian 12 machine needs only
# `make demo` or `make test`.
SHELL := /bin/bash
.SHELLFLAGS := -eo pipefail -c
ROOT := $(abspath $(dir $(lastword $(MAKEFILE_LIST))))
WS ?= $(ROOT)/.catkin_ws
override WS := $(abspath $(WS))
JOBS ?= 2
BUILD_TYPE ?= RelWithDebInfo
# catkin and rostest need Debian's python, not the pyenv one first on PATH.
export PATH := /usr/bin:$(PATH)
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
CMAKE_ARGS := -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) \
              -DCMAKE_EXPORT_COMPILE_COMMANDS=ON $(EXTRA_CMAKE_ARGS)
SETUP := source $(WS)/devel/setup.bash
CLI := $(WS)/devel/lib/tracked_planner/tracked_planner_cli

APT_PACKAGES := \
  ros-core-dev catkin python3-catkin-pkg ros-cmake-modules libroscpp-dev libtf2-dev \
  libtf2-ros-dev libtf2-eigen-dev libtf2-geometry-msgs-dev libgeometry-msgs-dev libnav-msgs-dev \
  libvisualization-msgs-dev libsensor-msgs-dev libstd-msgs-dev libstd-srvs-dev \
  ros-message-generation ros-message-runtime libactionlib-dev libactionlib-msgs-dev \
  python3-actionlib librostest-dev python3-rostest python3-rosbag librosbag-dev \
  python3-rosservice python3-rostopic python3-rosmsg python3-roslaunch rosbash rosout \
  python3-genpy python3-genmsg ros-robot-state-publisher liburdf-dev liburdfdom-dev \
  libompl-dev libode-dev liboctomap-dev octomap-tools libpcl-dev libeigen3-dev \
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libgtest-dev libbenchmark-dev \
  libnanoflann-dev libboost-graph-dev python3-matplotlib python3-numpy clang-format
VIEWER_PACKAGES := rviz xvfb imagemagick

.PHONY: all help deps deps-viewer deps-format ws build target test demo rviz-snapshot format format-check \
        clean bench-heuristic bench-map bench-planner bench-physics test-sanitize fuzz-build fuzz bench \
        bench-threads bench-full bench-cli

all: build

help:
	@echo "tracked_planner: make TARGET (targets that build install missing packages first)"
	@echo "  demo             build and plan up builtin:rescue's step and stairs -> demo_out/"
	@echo "  test             build and run every test (gtest + rostest); what .ci/run calls"
	@echo "  build            build the catkin workspace in .catkin_ws/"
	@echo "  target T=NAME    build one CMake target, e.g. T=test_planning"
	@echo "  format           clang-format the C++ sources in place"
	@echo "  format-check     fail if a C++ source is not clang-formatted"
	@echo "  rviz-snapshot    the demo in rviz under Xvfb -> demo_out/rviz.png"
	@echo "  bench            quick planner matrix (~10 min) -> bench/results/, bench/RESULTS.md"
	@echo "  bench-planner    heuristic against OMPL's sampler, flipper and real-scan scenarios (~1.5 h)"
	@echo "  bench-threads    thread scaling, k = 4, 8, 16 on 1 and 2 workers (~2 min)"
	@echo "  bench-full       the whole matrix (hours)"
	@echo "  bench-heuristic  terrain heuristic micro-benchmarks, one core"
	@echo "  bench-map        map pipeline (load, conditioning, graph) on the real and a 1e6-point scan"
	@echo "  bench-physics    track model benchmarks, one core"
	@echo "  test-sanitize    every gtest binary under ASan + UBSan in .ws_sanitize/"
	@echo "  fuzz             each libFuzzer target for FUZZ_SECONDS (60) in .ws_fuzz/"
	@echo "  deps             install missing Debian packages only"
	@echo "  clean            remove the workspaces and demo_out/"

# Installs only what is missing; apt-get update runs at most once per machine state.
define apt_install
	@missing=$$(dpkg-query -W -f='$${Package} $${Status}\n' $(1) 2>/dev/null \
	  | awk '$$NF != "installed" {print $$1}'; \
	  for p in $(1); do dpkg-query -W $$p >/dev/null 2>&1 || echo $$p; done); \
	missing=$$(echo $$missing | tr ' ' '\n' | sort -u | tr '\n' ' '); \
	if [ -n "$${missing// /}" ]; then \
	  echo "installing: $$missing"; \
	  $(SUDO) apt-get update -qq; \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends $$missing; \
	fi
endef

deps:
	$(call apt_install,$(APT_PACKAGES))

deps-viewer: deps
	$(call apt_install,$(VIEWER_PACKAGES))

# The package in the workspace is a folder of links to the repo's top-level entries (not one
# link to the repo, which contains the workspace: `rosrun`'s find would loop through it).
PKG_LINK_DIR := $(WS)/src/tracked_planner
ws:
	@[ ! -L $(PKG_LINK_DIR) ] || rm $(PKG_LINK_DIR)
	@mkdir -p $(PKG_LINK_DIR)
	@for entry in $(ROOT)/*; do ln -sfn $$entry $(PKG_LINK_DIR)/; done
	@find $(PKG_LINK_DIR) -maxdepth 1 -xtype l -delete

build: deps ws
	cd $(WS) && catkin_make $(CMAKE_ARGS) -j$(JOBS)
	@ln -sfn $(WS)/build/compile_commands.json $(ROOT)/compile_commands.json

# Builds one CMake target, e.g. `make target T=test_terrain WS=.ws_mine`.
target: deps ws
	cd $(WS) && catkin_make $(CMAKE_ARGS) -j$(JOBS) $(T)

test: build
	rm -rf $(WS)/build/test_results
	cd $(WS) && catkin_make $(CMAKE_ARGS) -j$(JOBS) tests
	cd $(WS) && catkin_make $(CMAKE_ARGS) -j1 run_tests | tee $(WS)/run_tests.log | grep -E '^\[( +OK|  FAILED|  PASSED|  SKIPPED|==========)|^SKIP|error|Error' || true
	@$(SETUP) && bash $(ROOT)/scripts/test_summary.sh $(WS)/build/test_results

# The main job on the bundled map: plan up the rescue world's 0.25 m step and stairs to the
# goal platform (its default start and goal), validate, draw.
demo: build
	@mkdir -p $(ROOT)/demo_out
	@$(SETUP) && rosrun tracked_planner tracked_planner_cli convert --in builtin:rescue \
	  --out $(ROOT)/demo_out/map.bt > /dev/null
	@$(SETUP) && rosrun tracked_planner tracked_planner_cli plan --map builtin:rescue \
	  --seed 1 --time-limit 60 --out $(ROOT)/demo_out

# The demo in rviz under Xvfb (no display needed): map, expanded motions and path in
# demo_out/rviz.png. Not part of `make test`.
rviz-snapshot: build deps-viewer
	@mkdir -p $(ROOT)/demo_out
	@$(SETUP) && bash $(ROOT)/scripts/rviz_snapshot.sh $(ROOT)/demo_out/rviz.png

# Planner benchmark (issues 15 and 17's acceptance): the heuristic (k = 16, lazily ranked; on 1
# and on 2 workers) against OMPL's sampler, side by side, 20 seeds of 60 s on the flippered
# robot's scenarios (stairs up and down, a 0.25 m step, a 0.3 m gap, rescue) and the four
# pairs on the real scan (skipped with a note when ../shared/data has no scan): about 1.5 h,
# most of it OMPL's sampler timing out on the stairs. Benchmarks run from the repository root with repo-relative paths,
# so the commands recorded in bench/RESULTS.md reproduce anywhere.
BENCH_OUT := bench/results
BENCH_REPORT := /usr/bin/python3 scripts/bench_report.py
BENCH_FLIPPER_SCENARIOS := stairs-up,stairs-down,step-25cm,gap-30cm,rescue
BENCH_REAL_SCAN_SCENARIOS := real-scan,real-scan-far,real-scan-back,real-scan-east
BENCH_PLANNER_SCENARIOS ?= $(BENCH_FLIPPER_SCENARIOS),$(BENCH_REAL_SCAN_SCENARIOS)
BENCH_PLANNER_ARGS ?= --planners kpiece --k none,16 --workers 1,2 --models surface \
                      --time-limit 60 --no-chain-check
bench-planner: build
	cd $(ROOT) && mkdir -p $(BENCH_OUT) && \
	$(CLI) bench --scenarios $(BENCH_PLANNER_SCENARIOS) --seeds 20 $(BENCH_PLANNER_ARGS) \
	  --out $(BENCH_OUT)/planner_results.json && \
	$(BENCH_REPORT) $(BENCH_OUT)/planner_results.json --markdown bench/RESULTS.md \
	  --section planner \
	  --title "Planner: heuristic-guided KPIECE1 against OMPL's own sampler (make bench-planner)"

# The side-by-side benchmark matrix: every run a real plan in its own process, raw JSON and
# plots in bench/results/, tables in bench/RESULTS.md (with the command).
# `make bench`: a quick matrix (under 10 minutes of runs); `make bench-full`: the whole matrix
# (hours; seeds, scenarios and the rest can be narrowed through the *_ARGS variables). The
# thread-scaling pass is separate so it can be run when the machine is otherwise quiet.
BENCH_QUICK_ARGS ?= --scenarios flat-far,step,stairs --planners kpiece --k none,16 \
                    --models surface --workers 1,2 --seeds 2 --time-limit 15 --map-repeats 1
BENCH_FULL_ARGS ?= --scenarios all --planners kpiece,rrt,sst --k none,1,2,4,8,16 \
                   --models surface,chain --seeds 10 --time-limit 60 --map-repeats 3
BENCH_THREADS_ARGS ?= --scenarios all --planners kpiece --k 4,8,16 --models surface \
                      --workers 1,2 --seeds 10 --time-limit 60 --map-repeats 0 --no-chain-check
bench-cli: deps ws
	cd $(WS) && catkin_make $(CMAKE_ARGS) -j$(JOBS) tracked_planner_cli
bench: bench-cli
	cd $(ROOT) && mkdir -p $(BENCH_OUT) && \
	$(CLI) bench $(BENCH_QUICK_ARGS) --out $(BENCH_OUT)/quick_results.json && \
	$(BENCH_REPORT) $(BENCH_OUT)/quick_results.json --markdown bench/RESULTS.md \
	  --section quick --title "Benchmark matrix, quick (make bench)" --plots $(BENCH_OUT)/quick
# Thread scaling on a quiet machine: k = 4, 8, 16 on 1 and 2 workers (about a minute of runs).
BENCH_THREADS_QUIET_ARGS ?= --scenarios flat-far,step,ramp-to-platform --planners kpiece \
                            --k 4,8,16 --models surface --workers 1,2 --seeds 3 --time-limit 30 \
                            --map-repeats 0 --no-chain-check
bench-threads: bench-cli
	cd $(ROOT) && mkdir -p $(BENCH_OUT) && \
	$(CLI) bench $(BENCH_THREADS_QUIET_ARGS) --out $(BENCH_OUT)/threads_results.json && \
	$(BENCH_REPORT) $(BENCH_OUT)/threads_results.json --markdown bench/RESULTS.md \
	  --section threads --title "Thread scaling on a quiet machine (make bench-threads)"
bench-full: bench-cli
	cd $(ROOT) && mkdir -p $(BENCH_OUT) && \
	$(CLI) bench $(BENCH_FULL_ARGS) --out $(BENCH_OUT)/full_results.json && \
	$(CLI) bench $(BENCH_THREADS_ARGS) --out $(BENCH_OUT)/full_threads.json && \
	$(BENCH_REPORT) $(BENCH_OUT)/full_results.json $(BENCH_OUT)/full_threads.json \
	  --markdown bench/RESULTS.md --section full \
	  --title "Benchmark matrix (make bench-full)" --plots $(BENCH_OUT)/full

# Terrain heuristic benchmark, pinned to one core (figures in bench/RESULTS.md).
bench-heuristic: deps ws
	cd $(WS) && catkin_make $(CMAKE_ARGS) -j$(JOBS) bench_heuristic
	taskset -c 0 $(WS)/devel/lib/tracked_planner/bench_heuristic $(BENCH_ARGS)

# Map pipeline benchmark (PCD read, octree, conditioning, graph), pinned to one core.
bench-map: deps ws
	cd $(WS) && catkin_make $(CMAKE_ARGS) -j$(JOBS) bench_map
	taskset -c 0 $(WS)/devel/lib/tracked_planner/bench_map $(BENCH_ARGS)

# Physics benchmark (both track models on flat, rubble, stairs and scanned floors; 20/40/80
# elements), one core.
bench-physics: deps ws
	cd $(WS) && catkin_make $(CMAKE_ARGS) -j$(JOBS) bench_physics
	taskset -c 0 $(WS)/devel/lib/tracked_planner/bench_physics $(BENCH_ARGS)

# ---------------------------------------------------------------------------------------------
# Sanitizers and fuzzing (docs/fuzzing.md). Neither is part of `make test`: both take long.
# ASan + UBSan (no recovery: UB fails the test) build in its own workspace, then every gtest
# binary runs once; findings and third-party suppressions are in docs/fuzzing.md.
SANITIZE_WS ?= $(ROOT)/.ws_sanitize
SANITIZE_TESTS ?= test_terrain test_traversability test_physics test_planning test_cli \
                  test_ros_messages
test-sanitize: deps
	$(MAKE) --no-print-directory ws WS=$(SANITIZE_WS)
	cd $(SANITIZE_WS) && catkin_make $(CMAKE_ARGS) -DTRACKED_PLANNER_SANITIZE=ON -j$(JOBS) \
	  $(SANITIZE_TESTS)
	bash $(ROOT)/scripts/sanitize_tests.sh $(SANITIZE_WS)/devel/lib/tracked_planner \
	  $(SANITIZE_WS)/sanitize_logs $(SANITIZE_TESTS)

# libFuzzer targets (fuzz/*_fuzz.cpp) built by clang with ASan + UBSan outside catkin, each run
# for FUZZ_SECONDS on its seed corpus (fuzz/corpus/NAME); `make fuzz FUZZ_TARGETS=pcd_fuzz`.
FUZZ_WS ?= $(ROOT)/.ws_fuzz
FUZZ_SECONDS ?= 60
FUZZ_TARGETS ?= octomap_message_fuzz octree_bt_fuzz octree_ot_fuzz pcd_fuzz ply_fuzz stl_fuzz \
                world_spec_fuzz
FUZZ_PACKAGES := clang-14 libclang-rt-14-dev cmake
fuzz-build: deps
	$(call apt_install,$(FUZZ_PACKAGES))
	@mkdir -p $(FUZZ_WS)
	cmake -S $(ROOT)/fuzz -B $(FUZZ_WS)/build -DCMAKE_C_COMPILER=clang-14 \
	  -DCMAKE_CXX_COMPILER=clang++-14 > $(FUZZ_WS)/cmake.log
	cmake --build $(FUZZ_WS)/build -j$(JOBS) -- $(FUZZ_TARGETS)

fuzz: fuzz-build
	bash $(ROOT)/scripts/fuzz.sh $(FUZZ_WS) $(FUZZ_SECONDS) $(FUZZ_TARGETS)

# Only clang-format is needed, so a format check runs before (and without) the full deps.
deps-format:
	$(call apt_install,clang-format)

format: deps-format
	find $(ROOT)/include $(ROOT)/src $(ROOT)/test $(ROOT)/bench $(ROOT)/fuzz \( -name '*.cpp' -o -name '*.h' \) \
	  -print0 | xargs -0 -r clang-format -i

format-check: deps-format
	find $(ROOT)/include $(ROOT)/src $(ROOT)/test $(ROOT)/bench $(ROOT)/fuzz \( -name '*.cpp' -o -name '*.h' \) \
	  -print0 | xargs -0 -r clang-format --dry-run -Werror

clean:
	rm -rf $(ROOT)/.catkin_ws $(ROOT)/.ws_* $(ROOT)/demo_out $(ROOT)/compile_commands.json
