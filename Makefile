# The README's commands. Everything is installed into a local .venv.
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.deps-installed
JOBS   ?= 2
export CARGO_BUILD_JOBS := $(JOBS)

.PHONY: run test build test-rust test-python bench lint clean

run: build
	$(VENV)/bin/funis analyze examples/thesis6/analysis.toml

test: build test-rust test-python

build: $(STAMP)
	VIRTUAL_ENV=$(abspath $(VENV)) $(VENV)/bin/maturin develop --release --quiet

$(STAMP): requirements.lock pyproject.toml
	test -x $(PY) || python3 -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -r requirements.lock
	touch $(STAMP)

test-rust:
	cargo test -p funis

test-python: build
	$(PY) -m pytest -q

bench: build
	cargo bench -p funis --bench geometric_workspace --bench catenary -- --noplot
	$(PY) benchmarks/run.py

lint:
	cargo clippy --workspace --all-targets -- -D warnings
	cargo fmt --check

clean:
	rm -rf $(VENV) target out
