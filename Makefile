# The two commands of the README: `make run` and `make test`. Both create .venv when needed.
# PYTHON: the first of python3.14 ... python3.11, python3 that is Python 3.11 or newer (or `make PYTHON=...`).
ifeq ($(origin PYTHON), undefined)
PYTHON := $(shell for p in python3.14 python3.13 python3.12 python3.11 python3; do \
	command -v $$p >/dev/null 2>&1 && $$p -c 'import sys; sys.exit(sys.version_info < (3, 11))' 2>/dev/null \
	&& { echo $$p; break; }; done)
endif
VENV := .venv
BIN := $(VENV)/bin
STAMP_RUN := $(VENV)/.installed-run
STAMP_TEST := $(VENV)/.installed-test
OUT ?= runs/office

.PHONY: run test lint typecheck docs unit bench clean

$(BIN)/python:
	@if [ -z "$(PYTHON)" ]; then \
		echo "error: bipedsim needs Python 3.11 or newer; none of python3.14 ... python3.11, python3 on PATH is." >&2; \
		echo "Install one (e.g. Debian: apt install python3.11-venv) or name it: make PYTHON=/path/to/python3.12" >&2; \
		exit 1; fi
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

$(STAMP_RUN): pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e .
	touch $@

# make test: the test extra, and rerun so that the --rerun test runs too
$(STAMP_TEST): pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e ".[test,rerun]"
	touch $@ $(STAMP_RUN)

run: $(STAMP_RUN)
	$(BIN)/bipedsim run office --video --size 960x544 --frames-per-step 4 --out $(OUT)
	@echo "outputs are in $(OUT)/ (report.json, footholds.csv, sensed.npz, topdown.png, run.mp4)"

lint: $(STAMP_TEST)
	$(BIN)/ruff check bipedsim tests scripts
	$(BIN)/lint-imports --no-cache

typecheck: $(STAMP_TEST)
	$(BIN)/mypy

# The manual (docs/, mkdocs.yml) into site/; --strict fails on a broken link, a missing page or API object.
docs: $(STAMP_TEST)
	NO_MKDOCS_2_WARNING=1 $(BIN)/mkdocs build --strict --site-dir site

unit: $(STAMP_TEST)
	$(BIN)/python -m pytest

test: lint typecheck docs unit

clean:
	rm -rf $(VENV) runs site .pytest_cache .mypy_cache .ruff_cache
