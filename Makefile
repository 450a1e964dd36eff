# The project's commands. `make uq` and `make test` do all their own set-up.
CARGO ?= cargo

.PHONY: uq test lint rust-test python-test fmus venv descriptions bench instructions clean

VENV := .venv
PYTHON := $(VENV)/bin/python
LIBRARY := target/release/libhexa_airship.so
FMU_DIR := target/fmu

## uq: the main job. Until the uncertainty study lands: the nominal mission.
uq: fmus venv
	$(CARGO) run --release --locked --bin airship_mission -- --out results/nominal_mission.csv
	@echo "wrote results/nominal_mission.csv"

## test: every check and every test.
test: lint rust-test python-test

## fmus: the three FMI 2.0 co-simulation FMUs in target/fmu/.
fmus:
	$(CARGO) build --locked --release --workspace
	./target/release/hexa_airship_packaging fmus $(LIBRARY) $(FMU_DIR)

## descriptions: regenerate the committed modelDescription/ files.
descriptions:
	$(CARGO) run --locked --release -p hexa_airship_packaging -- write-descriptions modelDescription

## venv: the pinned Python environment in .venv/.
venv: $(VENV)/.installed

$(VENV)/.installed: python/requirements.txt
	python3 -m venv $(VENV)
	$(VENV)/bin/pip install --quiet --disable-pip-version-check --requirement python/requirements.txt
	touch $@

python-test: fmus venv
	$(PYTHON) -m pytest tests/python -q -p no:cacheprovider

lint:
	$(CARGO) fmt --all -- --check
	$(CARGO) clippy --locked --release --all-targets -- -D warnings

rust-test:
	$(CARGO) test --locked --release

## bench: the criterion scenes (not part of test).
bench:
	$(CARGO) bench --locked --bench airship

## instructions: the deterministic benchmark, instruction counts under callgrind (not part of test).
instructions:
	tools/instruction_count.sh

clean:
	$(CARGO) clean
	rm -rf results
