# BakeBot-AKG: two commands.
#   make demo   set up if needed, then cook Afghan Biscuits (BakeBot Fig. 4) end to end in the simulator
#   make test   set up if needed, then run every test
SHELL := /bin/bash
.DEFAULT_GOAL := demo
PYTEST_ARGS ?=

.PHONY: setup demo test test-unit test-integration clean

setup:
	@scripts/setup.sh

demo: setup
	@source env.sh && bakebot-demo $(DEMO_ARGS)

test: setup
	@source env.sh && python -m pytest $(PYTEST_ARGS)

test-unit: setup
	@source env.sh && python -m pytest -m "not integration" $(PYTEST_ARGS)

test-integration: setup
	@source env.sh && python -m pytest -m integration $(PYTEST_ARGS)

clean:
	rm -rf ros2_ws/build ros2_ws/install ros2_ws/log ros2_ws/build.log .setup-stamps
	rmdir ros2_ws/src ros2_ws 2>/dev/null || true
