# The two commands of the README: `make run` and `make test`. Both create .venv and install into it.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
PYTEST_ARGS ?=

.PHONY: run test package translations clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)

# Reinstall whenever the project's metadata changes.
$(VENV)/.installed: pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -e .
	touch $@

$(VENV)/.installed-test: pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -e '.[test]'
	touch $(VENV)/.installed $@

run: $(VENV)/.installed
	$(BIN)/glove-rehab $(ARGS)

# Headless: no display is needed. Without one, the GUI tests run under a virtual X server (xvfb-run) when it
# is installed, so the 3D hand is drawn with OpenGL and screenshots land in out/screenshots; otherwise on
# Qt's offscreen platform (the hand is then drawn without OpenGL).
XVFB_RUN := $(shell command -v xvfb-run 2>/dev/null)
TEST_DISPLAY := $(if $(DISPLAY),,$(if $(XVFB_RUN),xvfb-run -a -s "-screen 0 1600x1000x24",QT_QPA_PLATFORM=offscreen))

# ruff first (pyproject.toml, [tool.ruff]): a lint error stops the run before the ~5 minutes of tests.
test: $(VENV)/.installed-test
	$(BIN)/ruff check .
	$(TEST_DISPLAY) $(BIN)/python -m pytest $(PYTEST_ARGS)

# A one-folder desktop build in dist/glove-rehab/ (PyInstaller; see README, "Packaging").
package: $(VENV)/.installed
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -e '.[package]'
	$(BIN)/pyinstaller --noconfirm --clean --distpath dist --workpath build/pyinstaller packaging/glove-rehab.spec

# The translations (resources/translations): lupdate collects every marked text of app/, assessment/ and glove/ into the
# .ts files (new ones unfinished, vanished ones dropped); after translating them (pyside6-linguist, or an editor),
# lrelease compiles the .qm files the window loads. Both are committed: a clean clone and the bundle need no step.
LANGUAGES_TS := resources/translations/glove_rehab_de.ts resources/translations/glove_rehab_es.ts
translations: $(VENV)/.installed
	$(BIN)/pyside6-lupdate -extensions py -locations none -no-obsolete -source-language en app assessment glove \
	    -ts $(LANGUAGES_TS)
	$(BIN)/pyside6-lrelease $(LANGUAGES_TS)

clean:
	rm -rf $(VENV) build dist *.egg-info .pytest_cache
