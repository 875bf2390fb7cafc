# The two commands of the README, and their parts.
#   make run    install what is missing, build, run the quick Lamarckian-vs-Darwinian job
#   make test   install what is missing, build, run every test; ends with "N passed, N failed"
SHELL := /bin/bash
# Debian's python3 (with catkin_pkg) must come before any other on PATH.
export PATH := /usr/bin:/bin:$(PATH)
# ccache (scripts/apt-packages.txt) keeps compiled objects; with paths taken relative to the
# workspace, the test of the install space builds its clean clone from the same cache.
export CCACHE_BASEDIR := $(CURDIR)
export CCACHE_NOHASHDIR := true
CATKIN := catkin_make --source . -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Release \
	-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache

.PHONY: deps build run test bench soak fault-study study-docs tidy clean

deps:
	@bash scripts/install_deps.sh

build: deps
	$(CATKIN)

run: build
	@bash scripts/run_main.sh

test: build
	@bash scripts/run_tests.sh

bench: build
	@bash lamarck_sim/scripts/bench.sh
	@bash lamarck_learning/scripts/bench_learning.sh
	@bash -c 'set +u; source devel/setup.bash; /usr/bin/python3 lamarck_evolution/scripts/bench_cluster.py'

# Not part of `make test` (minutes more): the reliability rostest with 20 master outages at random
# moments of its runs, every run to end as the unbroken one with no command typed.
soak: build
	@bash -c 'set +u; source devel/setup.bash; LAMARCK_MASTER_OUTAGES=20 rostest --text lamarck_tests reliability.test'

# Not part of `make test` (several minutes): a tiny study of both systems over 3 seeds while
# sim servers, learners and evolvers are killed and the master frozen at random moments; its run
# summaries must equal those of the same study undisturbed.
fault-study: build
	@bash -c 'set +u; source devel/setup.bash; /usr/bin/python3 test/scripts/fault_study.py'

# docs/study.md's tables and every picture of docs/ made again from the run summaries committed in
# docs/study/ (scripts/study_docs.py; `make test` checks that they are current).
study-docs: build
	@bash -c 'set +u; source devel/setup.bash; /usr/bin/python3 scripts/study_docs.py'

# Not part of `make test` (about 8 minutes): clang-tidy's default checks on every translation unit;
# exits 1 naming each warning (scripts/run_clang_tidy.sh).
tidy: build
	@bash scripts/run_clang_tidy.sh

clean:
	rm -rf build devel
