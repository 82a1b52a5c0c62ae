# hevcool: `make run` and `make test` do all the set-up on a fresh machine.
VENV   := .venv
PY     := $(VENV)/bin/python
TOOL   ?= pymoca
OUT    ?= out

.PHONY: setup build-fmus run test test-fast bench profile clean

setup: $(VENV)/.installed

$(VENV)/.installed: pyproject.toml tools/setup.sh
	bash tools/setup.sh

build-fmus: setup
	$(PY) -m hevcool.build --tool $(TOOL)

run: build-fmus
	$(VENV)/bin/hevcool compare --cycle WLTC --out $(OUT)/compare

test: build-fmus
	$(PY) -m pytest -q

bench: build-fmus
	$(PY) -m hevcool.bench

SCENARIO ?= full model WLTC hot
profile: build-fmus
	$(PY) -m hevcool.bench --profile "$(SCENARIO)"

clean:
	rm -rf fmus/*.fmu $(OUT)
