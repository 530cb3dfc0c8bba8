# mixedctl: set-up, tests and demo. Every target installs into .venv when needed.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed-stamp

.PHONY: install gl cross ccache test test-long lint demo generated pictures embedded bench clean

install: $(STAMP) gl

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[dev]'
	touch $(STAMP)

# EGL and Mesa for MuJoCo's offscreen rendering (mixedctl mujoco --video, MUJOCO_GL=egl) from
# Debian's packages, when missing (needs root, as in CI).
gl:
	@{ ldconfig -p | grep -q 'libEGL.so.1 ' && ldconfig -p | grep -q 'libEGL_mesa.so.0 '; } || { \
	  echo "installing EGL/Mesa from Debian's packages"; \
	  (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
	    --no-install-recommends libegl1 libegl-mesa0 libgl1-mesa-dri libgbm1 >/dev/null) \
	  || echo "warning: could not install EGL/Mesa; MuJoCo video tests will be skipped"; }

# Cortex-M cross compiler and QEMU's Cortex-M boards (the target bench) from Debian's
# packages, when missing (needs root, as in CI).
cross:
	@command -v arm-none-eabi-gcc >/dev/null 2>&1 || { \
	  echo "installing gcc-arm-none-eabi from Debian's packages"; \
	  (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
	    gcc-arm-none-eabi libnewlib-arm-none-eabi >/dev/null) \
	  || echo "warning: could not install gcc-arm-none-eabi; Cortex-M tests will be skipped"; }
	@command -v qemu-system-arm >/dev/null 2>&1 || { \
	  echo "installing qemu-system-arm from Debian's packages"; \
	  (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
	    --no-install-recommends qemu-system-arm >/dev/null) \
	  || echo "warning: could not install qemu-system-arm; target bench tests will be skipped"; }

# ccache for the test suite (tests/conftest.py compiles through it where it is installed: the
# suite builds the same C many times) from Debian's packages, when missing (needs root, as in CI)
ccache:
	@command -v ccache >/dev/null 2>&1 || { \
	  echo "installing ccache from Debian's packages"; \
	  (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
	    --no-install-recommends ccache >/dev/null) \
	  || echo "warning: could not install ccache; the tests compile without a cache"; }

# three workers on two cores: the tests wait on compilers, QEMU and subprocesses, and a third
# worker fills those waits (the measured times: docs/reliability.md)
test: install cross ccache
	$(PY) -m pytest -q -n 3

# the long tests: mixedctl verify with its defaults on every shipped robot, the 7-joint
# all-elastic arm's runs, rounds of concurrent processes (minutes of CPU: kept out of make
# test; CI runs them after it)
test-long: install cross ccache
	$(PY) -m pytest -q -n 2 --long

lint: install
	$(VENV)/bin/ruff check mixedctl tests
	$(VENV)/bin/ruff format --check mixedctl tests
	$(VENV)/bin/mypy

demo: install
	$(VENV)/bin/mixedctl analyze robots/2r_mixed.yaml
	$(VENV)/bin/mixedctl codegen robots/2r_mixed.yaml
	$(VENV)/bin/mixedctl simulate robots/2r_mixed.yaml --plot figures/2r_mixed
	$(VENV)/bin/mixedctl verify robots/2r_mixed.yaml

# Regenerate the committed reference C of the paper's arm.
generated: install
	$(VENV)/bin/mixedctl codegen robots/2r_mixed.yaml

# Rewrite the README's pictures (docs/images/) from the commands it shows; tests/test_front_page.py
# checks that they still match.
pictures: install
	$(VENV)/bin/mixedctl simulate robots/2r_mixed.yaml --plot build/pictures/fig --out build/pictures/gen
	cp build/pictures/fig/trajectories.png docs/images/paper_figure1.png
	$(VENV)/bin/mixedctl simulate robots/2r_mixed.yaml --scenario scenarios/1khz_encoders.yaml \
	  --plot build/pictures/real --out build/pictures/gen
	cp build/pictures/real/scenario_error.png docs/images/real_loop_2r.png
	$(VENV)/bin/mixedctl mujoco robots/ur5_mixed.yaml --still docs/images/ur5_mujoco.png \
	  --out build/pictures/gen

embedded: cross
	$(MAKE) -C examples/embedded

bench: install cross
	$(PY) benchmarks/run.py
	$(PY) benchmarks/scenarios.py
	$(PY) benchmarks/montecarlo.py
	$(PY) benchmarks/roundoff.py
	$(PY) benchmarks/target.py
	$(PY) benchmarks/mujoco_plant.py
	$(PY) benchmarks/exported.py
	$(PY) benchmarks/verify_shipped.py
	$(PY) benchmarks/identification.py
	$(PY) benchmarks/run.py --summary-only

clean:
	rm -rf $(VENV) .pytest_cache .mypy_cache .ruff_cache figures examples/embedded/build
