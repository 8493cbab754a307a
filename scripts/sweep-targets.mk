# Sweep targets for the top-level Makefile (include scripts/sweep-targets.mk after BUILD and JOBS are set).
#   make sweep-demo                 the small default sweep (examples/sweeps/demo.json) into BUILD/sweep-demo/
#   make sweep-report SWEEP=FILE    run (or finish) the sweep FILE and write its report into BUILD/sweep/NAME/
# Any sweep directly: make -f scripts/sweep.mk SWEEP=FILE -j N (docs/sweeps.md).
.PHONY: sweep-demo sweep-report
SWEEP_DEMO ?= examples/sweeps/demo.json
sweep-demo: build
	$(MAKE) -f scripts/sweep.mk SWEEP=$(SWEEP_DEMO) OUT=$(BUILD)/sweep-demo BIN=$(BUILD)/bin -j $(JOBS)
	@echo "sweep-demo: $(BUILD)/sweep-demo/results.csv and $(BUILD)/sweep-demo/report.html"
sweep-report: build
	$(MAKE) -f scripts/sweep.mk SWEEP=$(or $(SWEEP),$(SWEEP_DEMO)) BIN=$(BUILD)/bin -j $(JOBS) report
