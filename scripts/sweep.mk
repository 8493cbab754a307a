# Perturbation sweeps (docs/sweeps.md):  make -f scripts/sweep.mk SWEEP=examples/sweeps/X.json -j N
# Targets: all (cells, results.csv, report.html; the default), cells, results, report, plan, datasets,
# task TASK=i (cell number i, 1-based: one Slurm array task), collect (aggregate and report only
# the cells already done), clean-results. Slurm: scripts/sweep/slurm-submit.sh.
# Every cell is one pipeline (scripts/sweep/run-cell.sh); a finished cell has OUT/cells/ID/done and is not
# run again; a failed pipeline is a recorded result, not a Make error. Datasets are converted once into
# OUT/data/NAME.slf and perturbed at run time only.
SWEEP_DIR := $(patsubst %/,%,$(dir $(lastword $(MAKEFILE_LIST))))/sweep
SWEEP     ?= $(error give SWEEP=path/to/sweep.json)
BUILD     ?= build
BIN       ?= $(BUILD)/bin
OUT       ?= $(BUILD)/sweep/$(basename $(notdir $(SWEEP)))
export SLAM_DATA ?= $(abspath $(SWEEP_DIR)/../../../shared/data)

# --- The tools and their flags: the one place to change when a tool's command line changes. ---------
SLAM_FUZZ  ?= $(abspath $(BIN))/slam-fuzz
SLAM_RUN   ?= $(abspath $(BIN))/slam-run
SLAM_EVAL  ?= $(abspath $(BIN))/slam-eval
FUZZ_CONFIG_FLAG ?= -c
INPUT_FLAG       ?= -i
OUTPUT_FLAG      ?= -o
EVAL_JSON_FLAG   ?= --json
EVAL_FAIL_FLAGS  = $(if $(SWEEP_FAIL_APE),--fail-ape $(SWEEP_FAIL_APE)) \
                   $(if $(SWEEP_FAIL_RPE),--fail-rpe $(SWEEP_FAIL_RPE)) \
                   $(if $(SWEEP_FAIL_STUCK),--fail-stuck $(SWEEP_FAIL_STUCK)) \
                   $(if $(SWEEP_FAIL_TIME),--fail-time $(SWEEP_FAIL_TIME))
EVAL_FLAGS ?= $(EVAL_JSON_FLAG)
# -----------------------------------------------------------------------------------------------------
PYTHON ?= python3

.PHONY: all cells results report plan datasets task collect clean-results
.DELETE_ON_ERROR:
all: report

# The plan is remade (and Make restarts) whenever the sweep description or the expander changes.
$(OUT)/plan.mk: $(SWEEP) $(SWEEP_DIR)/expand.py $(SWEEP_DIR)/sweeplib.py
	$(PYTHON) $(SWEEP_DIR)/expand.py $(SWEEP) $(OUT)
include $(OUT)/plan.mk
plan: $(OUT)/plan.mk

# A dataset is converted once; the tools of the convert command are found in BIN first.
$(OUT)/data/%.slf: | $(OUT)/data/%.cmd
	PATH=$(abspath $(BIN)):$$PATH; sh -c "$$(cat $(OUT)/data/$*.cmd)" > $@.tmp && mv $@.tmp $@
datasets: $(SWEEP_DATASETS:%=$(OUT)/data/%.slf)

$(OUT)/cells/%/done:
	@SWEEP_FUZZ='$(SLAM_FUZZ)' SWEEP_RUN='$(SLAM_RUN)' SWEEP_EVAL='$(SLAM_EVAL)' \
	  SWEEP_EVAL_ARGS='$(strip $(EVAL_FLAGS) $(EVAL_FAIL_FLAGS) $(SWEEP_EVAL_EXTRA))' \
	  SWEEP_FUZZ_CONFIG_FLAG='$(FUZZ_CONFIG_FLAG)' SWEEP_INPUT_FLAG='$(INPUT_FLAG)' \
	  SWEEP_OUTPUT_FLAG='$(OUTPUT_FLAG)' $(SWEEP_DIR)/run-cell.sh $(OUT)/cells/$* $(abspath $(firstword $^))
	@echo "cell $* $$(tr '\n' ' ' < $@)$$($(SWEEP_DIR)/progress.sh $(OUT) $(SWEEP_NCELLS) $(SWEEP_STARTED) $(SWEEP_DONE_BEFORE))"

CELL_DONE := $(SWEEP_CELLS:%=$(OUT)/cells/%/done)
# Each cell's line ends with the sweep's progress (scripts/sweep/progress.sh): cells done of all, the rate
# of this make's cells since it began, the time left.
SWEEP_STARTED := $(shell date +%s.%N)
SWEEP_DONE_BEFORE := $(words $(wildcard $(CELL_DONE)))
cells: $(CELL_DONE)
task:
	@test -n "$(SWEEP_CELL_$(TASK))" || { echo "sweep: no cell number $(TASK) (1..$(SWEEP_NCELLS))" >&2; exit 2; }
	$(MAKE) -f $(firstword $(MAKEFILE_LIST)) SWEEP=$(SWEEP) OUT=$(OUT) BIN=$(BIN) $(OUT)/cells/$(SWEEP_CELL_$(TASK))/done

# Aggregation reads whatever cells are done: a missing cell is a row with status "missing".
results: $(OUT)/results.csv
$(OUT)/results.csv: $(CELL_DONE) $(SWEEP_DIR)/aggregate.py
	$(PYTHON) $(SWEEP_DIR)/aggregate.py $(OUT)
report: $(OUT)/report.html
$(OUT)/report.html: $(OUT)/results.csv $(SWEEP_DIR)/report.py
	$(PYTHON) $(SWEEP_DIR)/report.py $(OUT)

# The same aggregation and report over whatever cells are done, running none (the Slurm report job).
collect:
	$(PYTHON) $(SWEEP_DIR)/aggregate.py $(OUT)
	$(PYTHON) $(SWEEP_DIR)/report.py $(OUT)

clean-results:
	rm -rf $(OUT)/cells $(OUT)/results.csv $(OUT)/summary.csv $(OUT)/breakpoints.csv $(OUT)/report.html $(OUT)/plots $(OUT)/ran.log $(OUT)/not-recorded.log
