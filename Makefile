# MASC: the two commands of the README, plus helpers.
#   make demo   creates .venv when missing, installs the package, runs `masc demo`
#   make test   creates .venv, installs the package with its test extras (and the Debian packages the tests
#               need), runs ruff, mypy and pytest

PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP_RUN  := $(VENV)/.stamp-run
STAMP_TEST := $(VENV)/.stamp-test
DEBIAN_TEST_PACKAGES := chromium

.PHONY: demo test lint typecheck pytest bench clean debian-test-deps lock

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip

$(STAMP_RUN): pyproject.toml constraints.txt | $(BIN)/python
	$(BIN)/python -m pip install -q -c constraints.txt -e ".[ui]"
	touch $@

$(STAMP_TEST): pyproject.toml constraints.txt | $(BIN)/python
	$(BIN)/python -m pip install -q -c constraints.txt -e ".[ui,test]"
	touch $@ $(STAMP_RUN)

demo: $(STAMP_RUN)
	$(BIN)/masc demo

debian-test-deps:
	@missing=""; for p in $(DEBIAN_TEST_PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages:$$missing"; \
	  (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing >/dev/null) \
	    || echo "warning: could not install$$missing; browser tests will be skipped"; \
	fi

lint: $(STAMP_TEST)
	$(BIN)/ruff check $(wildcard src tests benchmarks examples)
	$(BIN)/ruff format --check $(wildcard src tests benchmarks examples)

typecheck: $(STAMP_TEST)
	$(BIN)/mypy

pytest: $(STAMP_TEST) debian-test-deps
	$(BIN)/python -m pytest -n 2 --dist loadfile

test: lint typecheck pytest

bench: $(STAMP_TEST)
	for b in benchmarks/*.py; do $(BIN)/python $$b || exit 1; done

lock: $(STAMP_TEST)  # re-pin constraints.txt to what is installed now
	{ sed -n '1,3p' constraints.txt; $(BIN)/python -m pip freeze --exclude-editable; } > constraints.tmp && mv constraints.tmp constraints.txt

clean:
	rm -rf $(VENV) runs .pytest_cache .mypy_cache .ruff_cache
