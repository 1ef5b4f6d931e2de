# houle: the entry point for users. `make demo` and `make test` do all the set-up.
SHELL := /bin/bash
BUILD ?= build
JOBS ?= $(shell nproc)
HOULE := $(BUILD)/houle
# The Python tools: modules of the package python/houle_tools, run from here (docs/running.md).
PY := PYTHONPATH=$(CURDIR)/python /usr/bin/python3 -m

# Debian packages the project needs (build, tests, benchmarks, plots).
DEBIAN_PACKAGES := cmake make g++ git libtomlplusplus-dev libcli11-dev libfmt-dev \
  nlohmann-json3-dev libgtest-dev libbenchmark-dev python3-numpy python3-matplotlib python3-pytest \
  libcairo2-dev pkgconf fonts-dejavu-core libcgal-dev libpugixml-dev zlib1g-dev \
  python3-vtk9 \
  libopenmpi-dev openmpi-bin

.PHONY: all deps build demo test bench clean format

all: build

# Install what is missing, and only that; apt-get update runs only when something must be installed.
deps:
	@missing=""; for p in $(DEBIAN_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "Installing Debian packages:$$missing"; \
	  SUDO=""; [ "$$(id -u)" = 0 ] || SUDO=sudo; \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing; \
	fi

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	@scripts/demo.sh $(HOULE)

# Tests run in parallel, one OpenMP thread each: oversubscribed OpenMP threads spin and crawl.
test: build
	cd $(BUILD) && OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive ctest --output-on-failure -j $(JOBS)

# Wave-flume validation (docs/validation/wave-flume.md): four frequencies, table and figures in
# results/wave-flume/. About 40 min of 2 cores in full; WAVE_FLUME_ARGS=--quick for a check.
.PHONY: validate-wave-flume
WAVE_FLUME_ARGS ?=
validate-wave-flume: build
	$(PY) houle_tools.validation.wave_flume --houle $(HOULE) $(WAVE_FLUME_ARGS)

# The quick wave-flume validation on 2 processes against the serial one (docs/cluster.md): the
# same table to 5e-3 relative, as the ctest validation.wave_flume_quick_mpi2. About 2 min of 2
# idle cores (2 processes that exchange a halo at every stage crawl on a loaded machine: 13 min at
# a load of 9).
.PHONY: validate-wave-flume-mpi
validate-wave-flume-mpi: build
	$(PY) houle_tools.validation.wave_flume --quick --threads 1 --houle $(HOULE) \
	  --out $(BUILD)/validation/wave-flume-quick
	$(PY) houle_tools.validation.wave_flume --quick --threads 1 --mpi 2 --houle $(HOULE) \
	  --out $(BUILD)/validation/wave-flume-quick-np2 --compare-with $(BUILD)/validation/wave-flume-quick

# Solitary waves on a wall (docs/validation/solitary.md): A/h = 0.1 .. 0.5, tables and figures in
# results/solitary/. About 1.5 h of one busy core in full; SOLITARY_ARGS=--quick for the ctest check.
.PHONY: validate-solitary
SOLITARY_ARGS ?=
validate-solitary: build
	$(PY) houle_tools.validation.solitary --houle $(HOULE) --threads 1 $(SOLITARY_ARGS)
# Triangular-jet validation (docs/validation/triangular-jet.md): alpha = 30..80 deg at three
# resolutions and c0 doubled; table and figures in results/triangular-jet/. About an hour of one
# core; TRIANGULAR_JET_ARGS=--quick for the check that make test runs.
.PHONY: validate-triangular-jet
TRIANGULAR_JET_ARGS ?=
validate-triangular-jet: build
	$(PY) houle_tools.validation.triangular_jet --houle $(HOULE) $(TRIANGULAR_JET_ARGS)

bench: build
	$(BUILD)/houle_bench --benchmark_counters_tabular=true

# Hardened input (docs/development.md). `make fuzz`: the case-file parser under libFuzzer (clang,
# AddressSanitizer, UndefinedBehaviorSanitizer) for FUZZ_SECONDS, seeded with cases/ and the kept
# regressions; a crash leaves its input in $(FUZZ_BUILD)/crash-*. `make test-asan`: the tests
# built with gcc's AddressSanitizer and UndefinedBehaviorSanitizer, any report fails them.
.PHONY: fuzz test-asan
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
FUZZ_PACKAGES := clang-14 libclang-rt-14-dev libomp-14-dev
SANITIZE := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
fuzz: deps
	@$(MAKE) --no-print-directory deps DEBIAN_PACKAGES="$(FUZZ_PACKAGES)"
	cmake -S . -B $(FUZZ_BUILD) -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=Debug \
	  -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link $(SANITIZE)" \
	  -DHOULE_BUILD_TESTS=OFF -DHOULE_BUILD_BENCH=OFF -DHOULE_BUILD_FUZZ=ON
	cmake --build $(FUZZ_BUILD) --target case_file_fuzz -j $(JOBS)
	mkdir -p $(FUZZ_BUILD)/corpus
	$(FUZZ_BUILD)/fuzz/case_file_fuzz -max_total_time=$(FUZZ_SECONDS) -timeout=10 \
	  -rss_limit_mb=2048 -max_len=8192 -dict=fuzz/case_file.dict -artifact_prefix=$(FUZZ_BUILD)/ \
	  $(FUZZ_BUILD)/corpus cases tests/case-file-regressions

ASAN_BUILD ?= build-asan
# The unit and regression tests; the quick validations and MPI comparisons run the sanitized
# binary for minutes each and are left to `make test`.
ASAN_CTEST_ARGS ?= -E '^(validation[.]|validate_|mpi[.])'
test-asan: deps
	cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
	  -DCMAKE_CXX_FLAGS="$(SANITIZE)" -DHOULE_BUILD_BENCH=OFF
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	cd $(ASAN_BUILD) && OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive \
	  ASAN_OPTIONS=detect_leaks=1:fast_unwind_on_malloc=0 LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan-suppressions.txt \
	  UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS) $(ASAN_CTEST_ARGS)
# houle against DualSPHysics on its own 2D dam break (docs/performance.md): 0.1 s on 2 threads,
# about 20 min of both cores before the optimisations; BENCH_COMPARE_ARGS=--quick runs 0.005 s.
# Then its 3D dam break with the column (bench/dambreak_3d_large.toml, 0.01 s). Side by side with
# a DualSPHysics binary: houle_tools.bench.compare --dsph BIN --dsph-case PREFIX (the docs).
.PHONY: bench-compare
BENCH_COMPARE_ARGS ?=
bench-compare: build
	$(PY) houle_tools.bench.compare --houle $(HOULE) $(BENCH_COMPARE_ARGS)
	$(PY) houle_tools.bench.compare --houle $(HOULE) --case 3d $(BENCH_COMPARE_ARGS)

# Scaling across processes (docs/performance.md, "Across processes (MPI)"): strong and weak
# scaling of the 2D dam break on 1-2 processes x 1-2 threads, the halo traffic, an MPI ping-pong,
# then the efficiency model at 64 and 1024 processes. About 5 min of 2 cores; BENCH_MPI_ARGS=--quick.
.PHONY: bench-mpi
BENCH_MPI_ARGS ?=
bench-mpi: build
	$(PY) houle_tools.bench.mpi_scaling --houle $(HOULE) --pingpong $(BUILD)/houle_mpi_pingpong \
	  --out results/mpi-scaling $(BENCH_MPI_ARGS)
	$(PY) houle_tools.bench.mpi_model results/mpi-scaling/scaling.json --out results/mpi-scaling/model.md

format:
	clang-format -i $$(git ls-files 'src/*.[ch]pp' 'tests/*.cpp' 'bench/*.cpp' 'fuzz/*.cpp')

clean:
	rm -rf $(BUILD)
