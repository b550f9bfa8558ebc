# Every target that runs the package depends on the install, so that each one
# works as the first command on a fresh clone.
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
NAME   ?=
ARGS   ?=

.PHONY: install test test-slow bench study report nightly
install: $(STAMP)

$(STAMP): setup.cfg pyproject.toml setup.py suspension/multibody/compiled_tire.c
	test -x $(PY) || python3 -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -e '.[dev]'
	touch $(STAMP)

test: $(STAMP)
	$(PY) -m pytest -q -m "not slow"

test-slow: $(STAMP)
	$(PY) -m pytest -q -m slow

bench: $(STAMP)
	$(PY) bench/run.py

study: $(STAMP)
	@test -n "$(NAME)" || { echo "usage: make study NAME=<study under studies/> [ARGS='--workers 4 --force']" >&2; exit 2; }
	$(VENV)/bin/suspension run studies/$(NAME).yaml $(ARGS)

report: $(STAMP)
	@test -n "$(NAME)" || { echo "usage: make report NAME=<study>" >&2; exit 2; }
	$(VENV)/bin/suspension report $(NAME) $(ARGS)

nightly: $(STAMP)
	$(VENV)/bin/suspension nightly $(if $(TAG),--tag $(TAG)) $(ARGS)

# The documentation site into site/ (offline, --strict: a broken link or reference fails).
.PHONY: docs
docs: $(STAMP)
	NO_MKDOCS_2_WARNING=1 $(VENV)/bin/mkdocs build --strict --site-dir site
