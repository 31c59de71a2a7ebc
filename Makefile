# The README's commands. Everything is installed into a local .venv.
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.deps-installed
JOBS   ?= 2
export CARGO_BUILD_JOBS := $(JOBS)
MESH_WHEELS := dm-control==1.0.52 example-robot-data==6.0.0

CHROMIUM := $(shell command -v chromium || command -v chromium-browser || command -v google-chrome)

.PHONY: run test build test-rust test-python bench lint clean screenshot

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
	# Headless Chromium for the browser tests of reports (issue 18): Debian's package, where apt-get
	# may run; elsewhere those tests are skipped with a message.
	command -v chromium >/dev/null 2>&1 || { [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1 && \
		apt-get update -qq >/dev/null && apt-get install -y -qq chromium >/dev/null; } || \
		echo "note: no chromium here (Debian's package): the browser tests of reports will be skipped"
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

# The README's picture: a report of the trajectory example that meets the pillar, in headless Chromium.
screenshot: build
	$(VENV)/bin/funis trajectory examples/trajectory/pillar_close.toml --out out/screenshot --no-progress --no-plot \
		> /dev/null; [ $$? -le 1 ]
	$(VENV)/bin/funis report out/screenshot --out out/screenshot/report.html
	$(CHROMIUM) --headless --no-sandbox --enable-unsafe-swiftshader --use-angle=swiftshader --hide-scrollbars \
		--window-size=1300,1040 --virtual-time-budget=15000 --screenshot=docs/report.png \
		file://$(abspath out/screenshot/report.html) 2> /dev/null

clean:
	rm -rf $(VENV) target out
