# The project's commands. `make uq` and `make test` do all their own set-up.
CARGO ?= cargo

.PHONY: uq test lint rust-lint python-lint rust-test python-test importer-test rust-fmi-test importer-table \
	fmus dist cross-targets platform-test platform-masters platform-runners mission-bin bench-fmus build-tools venv descriptions bench bench-cpu bench-ensemble bench-fmpy bench-uq instructions mutants clean c-harness-test fuzz fuzz-tools fuzz-cmin fuzz-seeds

VENV := .venv
PYTHON := $(VENV)/bin/python
HEXA_UQ := $(VENV)/bin/hexa-uq
RUFF := $(VENV)/bin/ruff
MYPY := $(VENV)/bin/mypy
FMU_DIR := target/fmu

# The FMUs' binary: linked by zig against glibc 2.17 (manylinux2014), so it loads
# on any x86-64 Linux with glibc 2.17 or newer. The `.2.17` suffix is read by
# cargo-zigbuild only: rustc builds for the host target, whose standard library
# rustup always has, so no `rustup target add` is needed.
PORTABLE_TARGET := x86_64-unknown-linux-gnu.2.17
PORTABLE_DIR := target/x86_64-unknown-linux-gnu/release
PORTABLE_LIBRARY := $(PORTABLE_DIR)/libhexa_airship.so
BUILD_VENV := target/build-tools-venv
ZIGBUILD := PATH="$(abspath $(BUILD_VENV))/bin:$$PATH" $(CARGO) zigbuild --locked --release

# `make dist`'s other platforms: Windows x86-64 (MinGW ABI, linked by zig against
# its MinGW-w64 import libraries) and Linux aarch64 (glibc 2.17, as on x86-64).
WINDOWS_TARGET := x86_64-pc-windows-gnu
AARCH64_TARGET := aarch64-unknown-linux-gnu
WINDOWS_LIBRARY := target/$(WINDOWS_TARGET)/release/hexa_airship.dll
AARCH64_LIBRARY := target/$(AARCH64_TARGET)/release/libhexa_airship.so
DIST_DIR := target/dist
# The foreign builds deny warnings (code compiled only there, such as what
# `cfg(target_arch)` leaves out, gets no host clippy run). The DLL exports what
# the Linux library exports (the 44 fmi2* and 75 fmi3* functions) and nothing
# else: zig's linker drops the export list rustc writes, and lld's MinGW mode
# then exports every symbol, so the list is taken from the Linux library and
# given to the linker as a module-definition file. The PE header gets a hash
# of the DLL's contents, not the link time, in its timestamp field (lld's
# /Brepro), so the same sources give the same DLL.
WINDOWS_EXPORTS := target/$(WINDOWS_TARGET)/hexa_airship.def
WINDOWS_FLAGS := CARGO_TARGET_X86_64_PC_WINDOWS_GNU_RUSTFLAGS="-D warnings -C link-arg=-Wl,/Brepro \
	-C link-arg=$(abspath $(WINDOWS_EXPORTS))"
AARCH64_FLAGS := CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_RUSTFLAGS="-D warnings"
ZIG_CC := $(BUILD_VENV)/bin/python -m ziglang cc
PLATFORM_MASTERS := target/platforms

# ecos's libecosc.so needs libtbb.so.12, which the `tbb` wheel puts in the venv's lib/.
ECOS_ENV := LD_LIBRARY_PATH="$(abspath $(VENV))/lib$${LD_LIBRARY_PATH:+:$$LD_LIBRARY_PATH}"
# bindgen (in the Rust `fmi` crate) needs the compiler's own headers (stddef.h).
BINDGEN_ENV := BINDGEN_EXTRA_CLANG_ARGS=-I/usr/lib/gcc/x86_64-linux-gnu/12/include
RUST_FMI := -p hexa_airship_rust_fmi_importer

## uq: the main job: the nominal mission, the paper's 100-sample Monte Carlo
## study (and the same with a controller told the true ambient), Sobol'
## indices, the convergence study (ensemble FMU: 1000 samples, 1024 Saltelli
## runs), figures and report, all in results/. Re-running resumes (but for
## the convergence study, which flies again).
uq:
	@# The Rust build and the venv's downloads overlap: they share nothing.
	$(MAKE) --no-print-directory -j2 fmus venv
	$(HEXA_UQ) nominal --out results/nominal
	$(HEXA_UQ) mc --out results/mc --no-report
	$(HEXA_UQ) mc --out results/mc-measured --controller-ambient measured --no-report
	$(HEXA_UQ) sensitivity --out results/sensitivity --base 32
	$(HEXA_UQ) convergence --out results/convergence --n 1000 --base 256
	@# Beyond the paper's box: T and p correlated through the site altitude, and an uncertain total mass.
	$(HEXA_UQ) mc --out results/mc-site --mode ensemble --ambient site-altitude --no-report
	$(HEXA_UQ) mc --out results/mc-mass --uncertain 'm_t=normal(9.392,0.1)' --no-report
	@# The polynomial-chaos surrogate beside the Saltelli indices.
	$(HEXA_UQ) surrogate --out results/surrogate --sensitivity results/sensitivity
	$(HEXA_UQ) report results/mc --nominal results/nominal --compare results/mc-measured --sensitivity results/sensitivity \
		--convergence results/convergence --surrogate results/surrogate --ambient-compare results/mc-site --ambient-compare results/mc-mass
	@echo "results in results/: the report is results/mc/report.md (figures in results/*/figures/)"

## test: every check and every test.
test: lint rust-test python-test importer-test platform-test

## fmus: the three FMUs, FMI 2.0 in target/fmu/ and FMI 3.0 in target/fmu/fmi3/ (the plant
## also model exchange), and the SSP of the pair, target/fmu/HexaAirship.ssp (portable binary).
## One compilation: the packaging tool is built for the portable target too (a glibc
## 2.17 binary runs here), so the FMUs cost no second build of the dependencies.
fmus: build-tools
	$(ZIGBUILD) -p hexa_airship -p hexa_airship_model -p hexa_airship_packaging --target $(PORTABLE_TARGET)
	$(PORTABLE_DIR)/hexa_airship_packaging fmus $(FMU_DIR) x86_64-linux=$(PORTABLE_LIBRARY)

## dist: the distributable archives in target/dist/: every FMU (FMI 2.0 and 3.0, the ensemble
## included) and the SSP, each FMU with the binaries of Linux x86-64, Windows x86-64 and Linux
## aarch64 (FMI 2.0: linux64 and win64; it names no aarch64 platform), from one Cargo.lock.
dist: fmus cross-targets
	mkdir -p $(dir $(WINDOWS_EXPORTS))
	{ echo EXPORTS; nm -D --defined-only $(PORTABLE_LIBRARY) | awk '$$3 ~ /^fmi[23]/ { print "    " $$3 }' | sort; } \
		>$(WINDOWS_EXPORTS)
	$(WINDOWS_FLAGS) $(ZIGBUILD) -p hexa_airship --lib --target $(WINDOWS_TARGET)
	$(AARCH64_FLAGS) $(ZIGBUILD) -p hexa_airship --lib --target $(AARCH64_TARGET).2.17
	$(PORTABLE_DIR)/hexa_airship_packaging fmus $(DIST_DIR) x86_64-linux=$(PORTABLE_LIBRARY) \
		x86_64-windows=$(WINDOWS_LIBRARY) aarch64-linux=$(AARCH64_LIBRARY)

## cross-targets: the Rust standard libraries of dist's other platforms (rustup target add).
cross-targets:
	tools/ensure-cross-targets.sh $(WINDOWS_TARGET) $(AARCH64_TARGET)

## mission-bin: the core library's CLI, the run the FMU tests compare with. The FMUs'
## compilation builds it too (same target, same profile), so it costs nothing more:
## $(PORTABLE_DIR)/airship_mission.
mission-bin: fmus

## bench-fmus: the benchmarks' pass-through baseline, HexaPassThrough (FMI 2.0 and 3.0), built
## from the same binary as the FMUs into target/fmu/bench/, apart from the product's FMUs.
bench-fmus: fmus
	$(PORTABLE_DIR)/hexa_airship_packaging bench-fmus $(FMU_DIR)/bench x86_64-linux=$(PORTABLE_LIBRARY)

## build-tools: cargo-zigbuild and zig (pinned, from PyPI) in target/build-tools-venv.
build-tools: $(BUILD_VENV)/.installed

$(BUILD_VENV)/.installed: tools/build-requirements.txt
	python3 -m venv $(BUILD_VENV)
	$(BUILD_VENV)/bin/pip install --quiet --disable-pip-version-check --requirement tools/build-requirements.txt
	touch $@

## descriptions: regenerate the committed modelDescription/ files (FMI 2.0, FMI 3.0, SSP).
descriptions:
	$(CARGO) run --locked --release -p hexa_airship_packaging -- write-descriptions modelDescription

## venv: the pinned Python environment in .venv/.
venv: $(VENV)/.installed

# Rebuilt from scratch whenever the pins change, so nothing outside
# requirements.txt survives in it; the hexa-uq package (editable: its source
# is python/src) is reinstalled when its metadata changes.
$(VENV)/.requirements: python/requirements.txt
	rm -rf $(VENV)
	python3 -m venv $(VENV)
	$(VENV)/bin/pip install --quiet --disable-pip-version-check --requirement python/requirements.txt
	touch $@

$(VENV)/.installed: $(VENV)/.requirements python/pyproject.toml
	$(VENV)/bin/pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation --editable python
	touch $@

python-test: fmus venv mission-bin
	$(PYTHON) -m pytest tests/python -q -p no:cacheprovider --durations=10

## importer-test: the FMUs (FMI 2.0 and 3.0, co-simulation and model exchange) and the
## SSP in FMPy, libcosim, ecos, the fmucontainer and the Rust `fmi` crate, against the
## core library's run; both checkers on the new FMUs; the portable binary's glibc needs.
importer-test: fmus venv mission-bin rust-fmi-test c-harness-test
	$(ECOS_ENV) $(PYTHON) -m pytest tests/importers -q -p no:cacheprovider -m "not platforms"

## platform-test: every platform binary of dist's archives flown through the whole mission by the
## C master of tests/platforms (FMI 2.0 and 3.0: the closed loop, the pair at 1 ms, the plant's
## model exchange, the ensemble; bad input): Windows under wine, aarch64 under qemu, compared with
## Linux x86-64; the DLL's imports and exports, the aarch64 library's glibc needs. Needs root (as
## CI runs): apt-get and debootstrap for the runners, unshare, mount and chroot for wine.
platform-test: dist venv mission-bin platform-masters
	root="$$(tools/ensure-platform-runners.sh)" && HEXA_WINE_ROOT="$$root" $(PYTHON) -m pytest \
		tests/importers/test_platforms.py -q -p no:cacheprovider --durations=5

## platform-masters: the C master of tests/platforms built for each platform by zig cc.
platform-masters: build-tools
	mkdir -p $(PLATFORM_MASTERS)
	$(ZIG_CC) -target x86_64-linux-gnu.2.17 $(MASTER_FLAGS) tests/platforms/master.c -ldl -lm -o $(PLATFORM_MASTERS)/master-x86_64-linux
	$(ZIG_CC) -target aarch64-linux-gnu.2.17 $(MASTER_FLAGS) tests/platforms/master.c -ldl -lm -o $(PLATFORM_MASTERS)/master-aarch64-linux
	$(ZIG_CC) -target x86_64-windows-gnu $(MASTER_FLAGS) tests/platforms/master.c -o $(PLATFORM_MASTERS)/master-x86_64-windows.exe
# No contraction of a*b+c into one FMA (clang's default on aarch64): the master's own
# RK4 must compute the same bits on every platform, so that only the FMU is compared.
MASTER_FLAGS := -std=c11 -O1 -ffp-contract=off -Wall -Wextra -Werror

## platform-runners: qemu-user with Debian's arm64 C library, and wine 10 in a cached Debian 13 chroot.
platform-runners:
	tools/ensure-platform-runners.sh >/dev/null

## rust-fmi-test: the Rust `fmi` crate as importer (installs libclang if missing).
rust-fmi-test: fmus mission-bin
	tools/ensure-libclang.sh
	$(BINDGEN_ENV) $(CARGO) clippy --locked --profile importer $(RUST_FMI) --all-targets -- -D warnings
	$(BINDGEN_ENV) $(CARGO) test --locked --profile importer $(RUST_FMI) -- --nocapture

## importer-table: the cross-importer table (Markdown) of docs/importers.md, on stdout.
importer-table: fmus venv mission-bin
	tools/ensure-libclang.sh
	$(BINDGEN_ENV) $(CARGO) build --locked --profile importer $(RUST_FMI)
	$(ECOS_ENV) $(PYTHON) tests/importers/importer_table.py

lint: rust-lint python-lint

rust-lint:
	$(CARGO) fmt --all -- --check
	python3 tools/rust_import_cycles.py src model/src packaging/src
	$(CARGO) clippy --locked --release --all-targets -- -D warnings
	RUSTDOCFLAGS="-D warnings" $(CARGO) doc --locked --release --no-deps

# The package is checked with mypy --strict; the tests too, except that
# FMPy's and distributed's untyped results and calls are allowed there.
python-lint: venv
	$(PYTHON) tools/python_import_cycles.py
	$(RUFF) check --config python/pyproject.toml python tests/python tools
	$(RUFF) format --check --config python/pyproject.toml python tests/python tools
	cd python && ../$(MYPY)
	$(MYPY) --config-file python/pyproject.toml tools
	$(MYPY) --config-file python/pyproject.toml --no-warn-return-any --allow-untyped-calls tests/python
	$(RUFF) check --config python/pyproject.toml examples
	$(RUFF) format --check --config python/pyproject.toml examples
	$(MYPY) --config-file python/pyproject.toml --allow-untyped-calls examples
	$(RUFF) format --check tests/importers
	$(RUFF) check tests/importers
	cd tests/importers && ../../$(MYPY) .

rust-test:
	$(CARGO) test --locked --profile test-opt

## c-harness-test (part of importer-test): a C master (tests/c_harness/harness.c, built
## with the system cc) dlopens each FMI 2.0 FMU's shipped binary and flies it under
## valgrind memcheck: no error, no definite leak.
C_HARNESS := target/c_harness
C_HARNESS_MODELS := HexaAirshipPlant HexaAirshipController HexaAirship
VALGRIND := valgrind --tool=memcheck --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite \
	--show-leak-kinds=definite --track-origins=yes --quiet
c-harness-test: fmus venv
	@command -v valgrind >/dev/null || { echo "c-harness-test: valgrind is not installed (apt-get install valgrind): the memory check cannot run" >&2; exit 1; }
	@command -v $(CC) >/dev/null || { echo "c-harness-test: no C compiler ($(CC)) is installed" >&2; exit 1; }
	mkdir -p $(C_HARNESS)
	$(CC) -std=c11 -O1 -g -Wall -Wextra -Werror tests/c_harness/harness.c -ldl -o $(C_HARNESS)/harness
	for m in $(C_HARNESS_MODELS); do rm -rf $(C_HARNESS)/$$m && $(PYTHON) -m zipfile -e $(FMU_DIR)/$$m.fmu $(C_HARNESS)/$$m || exit 1; done
	$(VALGRIND) $(C_HARNESS)/harness $(addprefix $(C_HARNESS)/,$(C_HARNESS_MODELS))

## fuzz: libFuzzer with AddressSanitizer on the FMI 2.0 C API for FUZZ_SECONDS
## (nightly toolchain; installs cargo-fuzz if missing), in FUZZ_JOBS processes
## (more than one: libFuzzer -jobs, each logging to fuzz-<n>.log). New inputs
## go to target/fuzz-corpus; findings to fuzz/artifacts/. Not part of test (the
## committed corpus is replayed there by tests/fmi2_fuzz_corpus.rs).
FUZZ_SECONDS ?= 60
FUZZ_JOBS ?= 1
CARGO_FUZZ_VERSION := 0.13.2
# -O: release without debug assertions (more executions a second; ASan stays on).
FUZZ_RUN := $(CARGO) +nightly fuzz run -O fmi2_calls
FUZZ_PARALLEL := $(if $(filter-out 1,$(FUZZ_JOBS)),-jobs=$(FUZZ_JOBS) -workers=$(FUZZ_JOBS))
fuzz: fuzz-tools
	mkdir -p target/fuzz-corpus
	$(FUZZ_RUN) target/fuzz-corpus fuzz/corpus/fmi2_calls -- $(FUZZ_PARALLEL) -max_total_time=$(FUZZ_SECONDS) \
		-timeout=30 -max_len=2048 -print_final_stats=1

fuzz-tools:
	@$(CARGO) +nightly fuzz --version >/dev/null 2>&1 || $(CARGO) +nightly install cargo-fuzz --locked --version $(CARGO_FUZZ_VERSION)

## fuzz-cmin: merge target/fuzz-corpus into the committed corpus, minimised.
fuzz-cmin: fuzz-tools
	mkdir -p target/fuzz-corpus
	cp -n target/fuzz-corpus/* fuzz/corpus/fmi2_calls/ 2>/dev/null || true
	$(CARGO) +nightly fuzz cmin -O fmi2_calls fuzz/corpus/fmi2_calls -- -max_len=2048

## fuzz-seeds: structured seeds for the corpus from the model-based test's generator.
fuzz-seeds:
	FUZZ_SEEDS=$(abspath fuzz/corpus/fmi2_calls) $(CARGO) test --locked --release --test fmi2_state_machine write_fuzz_seeds -- --ignored

## bench: the criterion scenes, the FMU through its C ABI among them (not part of test).
bench:
	$(CARGO) bench --locked --bench airship

## bench-cpu: CPU time per derivative, per step (core, FMU, pass-through) and of the mission,
## which unlike the wall clock does not count waiting for a core (not part of test).
bench-cpu:
	$(CARGO) build --locked --release --bin airship_mission --example fmu_steps
	python3 tools/cpu_times.py

## bench-fmpy: fmpy.simulate_fmu of the 150 s mission (0.01 s output interval, one
## instance reused), HexaAirship and the HexaPassThrough baseline (not part of test).
bench-fmpy: bench-fmus venv
	$(PYTHON) tools/bench_fmpy.py $(FMU_DIR)/HexaAirship.fmu $(FMU_DIR)/bench/HexaPassThrough.fmu

## bench-ensemble: missions per second of the ensemble (N = 8, 100, 1000) against scalar loops (not part of test).
bench-ensemble:
	$(CARGO) bench --locked --bench ensemble

## bench-uq: wall and CPU time of the study's commands (100 samples with the ensemble FMU and
## with the closed-loop FMU, the report on top, 10^4 samples with the ensemble FMU) and their
## phases, as a Markdown table (not part of test; BENCH_UQ_FLAGS=--skip-10k leaves out the
## 10^4 samples).
bench-uq: fmus venv
	$(PYTHON) python/benchmarks/bench_uq.py $(BENCH_UQ_FLAGS)

## instructions: the deterministic benchmark and the figures of record: instruction counts under
## callgrind of the scalar mission, the per-step scenes and the ensemble (library and FMU, per
## vehicle per 150 s mission), built as `make fmus` builds (not part of test).
instructions: build-tools
	tools/instruction_count.sh

## mutants: break guarded lines on purpose and check their tests fail (not part of test).
mutants: venv
	$(PYTHON) tools/mutants.py

clean:
	$(CARGO) clean
	rm -rf results
