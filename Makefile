# BakeBot-AKG: two commands.
#   make demo   set up if needed, then cook Afghan Biscuits (BakeBot Fig. 4) end to end in the simulator
#   make test   set up if needed, then run every test
SHELL := /bin/bash
.DEFAULT_GOAL := demo
PYTEST_ARGS ?=
# two pytest workers (the CI runner's two cores); a test file stays on one worker. PYTEST_WORKERS=0 runs in one process
PYTEST_WORKERS ?= 2
XDIST = $(if $(filter 0,$(PYTEST_WORKERS)),,-n $(PYTEST_WORKERS) --dist loadfile)

.PHONY: setup demo test test-unit test-integration clean

setup:
	@scripts/setup.sh

demo: setup
	@source env.sh && bakebot-demo $(DEMO_ARGS)

test: setup
	@source env.sh && python -m pytest $(XDIST) $(PYTEST_ARGS)

test-unit: setup
	@source env.sh && python -m pytest $(XDIST) -m "not integration" $(PYTEST_ARGS)

test-integration: setup
	@source env.sh && python -m pytest $(XDIST) -m integration $(PYTEST_ARGS)

clean:
	rm -rf ros2_ws/build ros2_ws/install ros2_ws/log ros2_ws/build.log .setup-stamps
	rmdir ros2_ws/src ros2_ws 2>/dev/null || true
