# The project's commands. `make uq` and `make test` do all their own set-up.
CARGO ?= cargo

.PHONY: uq test lint rust-test bench clean

## uq: the main job. Until the uncertainty study lands: the nominal mission.
uq:
	$(CARGO) run --release --locked --bin airship_mission -- --out results/nominal_mission.csv
	@echo "wrote results/nominal_mission.csv"

## test: every check and every test.
test: lint rust-test

lint:
	$(CARGO) fmt --all -- --check
	$(CARGO) clippy --locked --release --all-targets -- -D warnings

rust-test:
	$(CARGO) test --locked --release

## bench: the criterion scenes (not part of test).
bench:
	$(CARGO) bench --locked --bench airship

clean:
	$(CARGO) clean
	rm -rf results
