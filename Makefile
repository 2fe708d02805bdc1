# wearlife — set-up, demo and tests. Every target creates .venv on first use.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
HYDRO  := $(VENV)/.hydro
DEMO_OUT ?= demo-output
# one pytest worker per core; a test file stays on one worker (its module fixtures run once)
PARALLEL ?= -n auto --dist loadfile

.PHONY: demo test test-fast lint clean

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e ".[test]"
	touch $(STAMP)

# the hydro extra (capytaine, live BEM) for the tests that solve a mesh: about 100 s to
# install, about 2 min of tests (tests/test_hydro_live.py, test_hydro.py -k live)
$(HYDRO): $(STAMP)
	$(BIN)/pip install --quiet -e ".[test,hydro]"
	touch $(HYDRO)

## demo: set up (wearlife with its test extras) and run the bundled WEC case
demo: $(STAMP)
	$(BIN)/wearlife demo -o $(DEMO_OUT) --overwrite

## test: set up with test and hydro extras, lint, and run the test suite
test: $(HYDRO)
	$(BIN)/ruff check src tests benchmarks scripts
	$(BIN)/python -m pytest -q $(PARALLEL)

## test-fast: the quick loop: lint and every test not marked slow, with the 10 slowest shown
test-fast: $(STAMP)
	$(BIN)/ruff check src tests benchmarks scripts
	$(BIN)/python -m pytest -q $(PARALLEL) -m "not slow" --durations=10

lint: $(STAMP)
	$(BIN)/ruff check src tests benchmarks scripts
	$(BIN)/ruff format --check src tests benchmarks scripts

clean:
	rm -rf $(VENV) $(DEMO_OUT) .pytest_cache
