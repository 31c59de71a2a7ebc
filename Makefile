# The README's commands. Everything is installed into a local .venv.
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.deps-installed
JOBS   ?= 2
export CARGO_BUILD_JOBS := $(JOBS)
MESH_WHEELS := dm-control==1.0.52 example-robot-data==6.0.0

.PHONY: run test build test-rust test-python bench lint clean

run: build
	$(VENV)/bin/funis analyze examples/thesis6/analysis.toml

test: build test-rust test-python

build: $(STAMP)
	VIRTUAL_ENV=$(abspath $(VENV)) $(VENV)/bin/maturin develop --release --quiet

$(STAMP): requirements.lock pyproject.toml Makefile
	test -x $(PY) || python3 -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -r requirements.lock
	# Test meshes, read in place from these wheels (issue 5): no dependencies.
	$(PY) -m pip install --quiet --disable-pip-version-check --no-deps $(MESH_WHEELS)
	touch $(STAMP)

test-rust: $(STAMP)
	cargo test -p funis
	FUNIS_TEST_MESHES=$$($(PY) -c "import sysconfig; print(sysconfig.get_paths()['purelib'])") \
		cargo test -p funis --test collision_real_meshes -- --include-ignored

test-python: build
	$(PY) -m pytest -q

bench: build
	FUNIS_TEST_MESHES=$$($(PY) -c "import sysconfig; print(sysconfig.get_paths()['purelib'])") \
		cargo bench -p funis --bench geometric_workspace --bench catenary --bench collision --bench statics -- --noplot
	$(PY) -m benchmarks.run

lint: $(STAMP)
	cargo clippy --workspace --all-targets -- -D warnings
	cargo fmt --check
	$(VENV)/bin/ruff check python tests benchmarks conftest.py
	$(VENV)/bin/mypy

clean:
	rm -rf $(VENV) target out
