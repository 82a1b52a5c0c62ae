# hevcool: `make run` and `make test` do all the set-up on a fresh machine.
VENV   := .venv
PY     := $(VENV)/bin/python
TOOL   ?= pymoca
OUT    ?= out

.PHONY: setup build-fmus run test test-slow bench profile sensitivity clean

setup: $(VENV)/.installed

$(VENV)/.installed: pyproject.toml tools/setup.sh
	bash tools/setup.sh

build-fmus: setup
	$(PY) -m hevcool.fmu_builder --tool $(TOOL)

run: build-fmus
	$(VENV)/bin/hevcool compare --cycle WLTC --out $(OUT)/compare

# the test suite without the long scenarios (under 15 min), and the long scenarios (CI runs both)
test: build-fmus
	$(PY) -m pytest -q -m "not slow"

test-slow: build-fmus
	$(PY) -m pytest -q -m slow

bench: build-fmus
	$(PY) -m hevcool.bench

SCENARIO ?= full model WLTC hot
profile: build-fmus
	$(PY) -m hevcool.bench --profile "$(SCENARIO)"

# the README's sensitivity section: table in $(OUT)/sensitivity/sensitivity.md, chart copied to docs/figures
sensitivity: build-fmus
	$(VENV)/bin/hevcool sensitivity --cycle WLTC --out $(OUT)/sensitivity
	cp $(OUT)/sensitivity/tornado.png docs/figures/sensitivity_wltc.png

clean:
	rm -rf fmus/*.fmu $(OUT)
