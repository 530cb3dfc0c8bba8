# mixedctl: set-up, tests and demo. Every target installs into .venv when needed.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed-stamp

.PHONY: install test lint demo clean

install: $(STAMP)

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[dev]'
	touch $(STAMP)

test: install
	$(PY) -m pytest -q

lint: install
	$(VENV)/bin/ruff check mixedctl tests
	$(VENV)/bin/ruff format --check mixedctl tests
	$(VENV)/bin/mypy

demo: install
	$(VENV)/bin/mixedctl analyze robots/2r_mixed.yaml
	$(VENV)/bin/mixedctl simulate robots/2r_mixed.yaml --plot figures/2r_mixed
	$(VENV)/bin/mixedctl verify robots/2r_mixed.yaml

clean:
	rm -rf $(VENV) .pytest_cache .mypy_cache .ruff_cache figures
