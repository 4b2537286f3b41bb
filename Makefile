# The two commands README shows: `make demo` and `make test`. Both set up .venv first.
PYTHON ?= python3
VENV := .venv
STAMP := $(VENV)/.installed
DEMO_OUT ?= demo_out

.PHONY: demo test setup clean

setup: $(STAMP)

$(STAMP): pyproject.toml tools/bootstrap.sh tools/constraints.txt
	PYTHON=$(PYTHON) VENV=$(VENV) bash tools/bootstrap.sh
	touch $@

demo: $(STAMP)
	$(VENV)/bin/supermvs demo --out $(DEMO_OUT)

# A pytest worker per core, at most 4 (each holds up to 3 GB, and the engines thread themselves), each
# taking a whole test file at a time (a file's tests share module fixtures: a Ray cluster, a fresh install).
test: $(STAMP)
	$(VENV)/bin/python -m pytest -q -n auto --maxprocesses 4 --dist loadfile

clean:
	rm -rf $(VENV) $(DEMO_OUT) .pytest_cache
