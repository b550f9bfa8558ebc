# Every target that runs the package depends on the install, so that each one
# works as the first command on a fresh clone. The versions come from
# requirements/lock.txt (pip constraints), so a fresh machine gets what the tests
# were last run with; `make lock` refreshes it, `make test-latest` tries the newest.
VENV   := .venv
PY     := $(VENV)/bin/python
LOCK   := requirements/lock.txt
STAMP  := $(VENV)/.installed
DEV    := $(VENV)/.installed-dev
PIP    := -m pip install --quiet --disable-pip-version-check -c $(LOCK)
NAME   ?=
ARGS   ?=

.PHONY: install install-dev test test-slow test-latest lock bench study report nightly
install: $(STAMP)
install-dev: $(DEV)

# What a study needs: the package and its runtime libraries.
$(STAMP): setup.cfg pyproject.toml setup.py suspension/tire/compiled_tire.c $(LOCK)
	@echo "installing suspension and its libraries (exudyn, numpy, pandas, ...) into $(VENV): first time only, about 1-3 minutes" >&2
	test -x $(PY) || python3 -m venv $(VENV)
	$(PY) $(PIP) -e .
	touch $(STAMP)

# What the tests need on top: pytest, mypy, dask, ... (the dev extras).
$(DEV): $(STAMP)
	@echo "installing the test tools (pytest, mypy, dask, ...) into $(VENV): first time only, about 1 minute" >&2
	$(PY) $(PIP) -e '.[dev]'
	touch $(DEV)

test: $(DEV)
	$(PY) -m pytest -q -m "not slow"

test-slow: $(DEV)
	$(PY) -m pytest -q -m slow

# The tests against the newest releases, in a venv of their own; first the drift from the lock.
test-latest:
	rm -rf .venv-latest && python3 -m venv .venv-latest
	.venv-latest/bin/python -m pip install --quiet --disable-pip-version-check --upgrade -e '.[dev]'
	-.venv-latest/bin/python requirements/drift.py
	.venv-latest/bin/python -m pytest -q -m "not slow"

# Resolve the dev extras afresh (the newest releases) and write them as the lock.
lock:
	rm -rf .venv-lock && python3 -m venv .venv-lock
	.venv-lock/bin/python -m pip install --quiet --disable-pip-version-check '.[dev]'
	{ echo "# pip constraints: every library the package and its tests install, as 'make lock' resolved them"; \
	  echo "# on $$(date -u +%Y-%m-%d) ($$(.venv-lock/bin/python -c 'import platform; print("Python", platform.python_version(), platform.machine())'))."; \
	  .venv-lock/bin/python -m pip freeze --exclude-editable | grep -v -i '^suspension\b'; } > $(LOCK).tmp.$$$$ \
	  && mv $(LOCK).tmp.$$$$ $(LOCK)
	rm -rf .venv-lock

bench: $(DEV)
	$(PY) bench/run.py

# The CLI resolves NAME (./studies, then the shipped ones; did-you-mean) and decides the exit code.
study: $(STAMP)
	@test -n "$(NAME)" || { echo "usage: make study NAME=<study> [ARGS='--workers 4 --force']" >&2; exit 2; }
	$(VENV)/bin/suspension run $(NAME) $(ARGS)

report: $(STAMP)
	@test -n "$(NAME)" || { echo "usage: make report NAME=<study>" >&2; exit 2; }
	$(VENV)/bin/suspension report $(NAME) $(ARGS)

nightly: $(STAMP)
	$(VENV)/bin/suspension nightly $(if $(TAG),--tag $(TAG)) $(ARGS)

# The documentation site into site/, offline and strictly (a broken link, anchor or missing API page
# fails); mkdocs comes with the dev extras.
.PHONY: docs
docs: $(DEV)
	NO_MKDOCS_2_WARNING=1 $(VENV)/bin/mkdocs build --strict --site-dir site
