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

test: $(STAMP)
	$(VENV)/bin/python -m pytest -q

clean:
	rm -rf $(VENV) $(DEMO_OUT) .pytest_cache
