# Numerical rheometer for wet granular soils: one target per figure and table.
# `make help` lists the targets. Python is Debian's system interpreter: YADE and dolfinx bind to
# it, not to a pyenv python3 that may come first on PATH.
PYTHON := /usr/bin/python3
export PYTHONPATH := $(CURDIR)
export OMPI_ALLOW_RUN_AS_ROOT := 1
export OMPI_ALLOW_RUN_AS_ROOT_CONFIRM := 1
export OMP_NUM_THREADS ?= 1
PYTEST_ARGS ?= -m "not slow"

DEBIAN_PACKAGES = yade python3-dolfinx python3-numpy python3-scipy python3-pandas \
                  python3-matplotlib python3-pytest python3-distributed

JOBS ?= 2

.PHONY: help deps test test-all demo fig6 bench-contact batch quick-cell fig10 sim-fig10 \
        dry-sweep sim-dry-sweep campaign-fig11 campaign-fig12 campaign-fig13 campaign-true3d \
        campaign-periodic fig-cells sim-fig-cells fig11 fig12 fig13 sim-fig11 sim-fig12 \
        sim-fig13 table3 stress-collapse stiffness-check claims campaign-status true3d \
        sim-true3d true3d-packing sim-true3d-packing seed-scatter long-strain check-runs report sim-rheology rheology \
        sim-low-pressure cohesion-vs-stress

## help: list the targets
help:
	@grep -hE '^## ' $(MAKEFILE_LIST) | sed 's/^## /  /'

## deps: apt-get install the Debian packages that are missing (idempotent)
deps:
	@missing=$$(for p in $(DEBIAN_PACKAGES); do \
	    dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q 'install ok installed' || echo $$p; \
	  done); \
	if [ -n "$$missing" ]; then \
	  echo "make deps: installing" $$missing; \
	  SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
	  $$SUDO apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq --no-install-recommends $$missing; \
	else echo "make deps: all Debian packages present"; fi

## test: install what is missing, then run the test suite (slow tests deselected)
test: deps
	$(PYTHON) -m pytest -q $(PYTEST_ARGS) tests

## test-all: the test suite including the slow tests
test-all: PYTEST_ARGS =
test-all: test

## demo: install what is missing, then a small end-to-end case: calculator, Fig. 6, two-grain
##       YADE check, a short collapse; it prints where its outputs are
demo: deps
	@echo "== water forces at S = 10 % (Eqs 2-10)"
	$(PYTHON) -m capillary_law --saturation 0.1
	@echo "== Fig. 6 (into runs/demo; make fig6 rebuilds the committed one)"
	$(PYTHON) -m postprocess.fig6 --out-dir runs/demo
	@echo "== two-grain YADE check of the contact law (Eq. 23)"
	$(PYTHON) -m yade_scripts.two_grain --saturation 0.1 --out runs/demo/two_grain.csv
	@echo "== quick shear cell (300 grains, dry)"
	rm -rf runs/demo/quick_cell
	$(MAKE) --no-print-directory quick-cell
	@echo "== short column collapse (FEniCSx)"
	$(MAKE) --no-print-directory demo-collapse
	@echo "demo outputs: runs/demo/figures/fig6.png, runs/demo/results/fig6.csv, runs/demo/two_grain.csv," \
	  "runs/demo/quick_cell/ (summary.json, timeseries.csv, profiles.csv), runs/collapse/"

## batch: run the rows of a yade-batch table as Dask tasks, TABLE=... [LINES=5-8] [JOBS=2]
##        [SCHEDULER=tcp://host:8786 | SCHEDULER_FILE=sched.json]: JOBS single-threaded workers
##        on this machine, or the workers of a running Dask scheduler; rows done are skipped,
##        interrupted rows resume; logs in runs/logs/<table>.<run id>.log; fails (exit status
##        non-zero) naming each row that failed, its exit status and log (yade_scripts/campaign.py)
batch: deps
	@test -n "$(TABLE)" || { echo "make batch: give TABLE=yade_scripts/tables/<name>.table" >&2; exit 2; }
	$(PYTHON) -m yade_scripts.shear_cell --check-table $(TABLE) $(if $(LINES),--lines $(LINES))
	$(PYTHON) -m yade_scripts.campaign $(TABLE) $(if $(LINES),--lines $(LINES)) \
	  $(if $(SCHEDULER),--scheduler $(SCHEDULER),$(if $(SCHEDULER_FILE),--scheduler-file $(SCHEDULER_FILE),--workers $(JOBS)))

## quick-cell: a quick shear cell (Table 2 case 1, dry, strain 3) end to end, about 10 s
quick-cell:
	$(PYTHON) -m yade_scripts.shear_cell --case 1 --inertia-number 0.05 --strain-limit 3 \
	  --min-strain 3 --out-dir runs/demo --run-id quick_cell

## dry-sweep: figure of the first dry sweep from results/dry_sweep.csv, seconds
dry-sweep:
	$(PYTHON) -m postprocess.dry_sweep

## sim-dry-sweep: run the dry sweep (yade_scripts/tables/dry_sweep.table), then the figure
sim-dry-sweep:
	$(MAKE) batch TABLE=yade_scripts/tables/dry_sweep.table
	$(PYTHON) -m postprocess.dry_sweep --collect

## fig10: Fig. 10, size study of Table 2, from results/fig10.csv, seconds
fig10:
	$(PYTHON) -m postprocess.fig10

## sim-fig10: run the size-study rows (fig10.table and the case 2 rows of dry_sweep.table)
sim-fig10:
	$(MAKE) batch TABLE=yade_scripts/tables/fig10.table
	$(MAKE) batch TABLE=yade_scripts/tables/dry_sweep.table LINES=5-10
	$(PYTHON) -m postprocess.fig10 --collect

## check-runs: the integrity check of every run folder, the rheometer's (steps one window apart,
##        params.json present and matching, summary recomputable from the series) and the DEM
##        collapses' (runs/collapse_dem/: outputs complete, summary = last output); exit 2
##        naming a damaged one
check-runs:
	$(PYTHON) -m postprocess.check_runs

## report: REPORT.md and REPORT.html, what holds, from the committed results, seconds
report:
	$(PYTHON) -m postprocess.report

## sim-rheology: the saturation-law campaign of the wall-free cell (yade_scripts/tables/
##        saturation_law.table, about 12 h of one job); rows done are skipped
sim-rheology:
	$(MAKE) batch TABLE=yade_scripts/tables/saturation_law.table

## rheology: the saturation-based law of the wall-free cell from the committed runs (fits of six
##        forms, cross-validation by normal stress, the cohesion closure, results/rheology.json,
##        figures/saturation_law.png), seconds; with MATERIAL=materials/<name>.toml [JOBS=2]: a
##        user's material, its preset table run (about half an hour of one job), its mu(I) fitted
##        and its cohesion from the closure, results/materials/<name>/ (postprocess/material_law.py)
rheology:
ifdef MATERIAL
	$(PYTHON) -m postprocess.material_law $(MATERIAL) --workers $(JOBS)
else
	$(PYTHON) -m postprocess.saturation_law
endif

## sim-low-pressure: the periodic cell below the law's domain, dry and S = 20 % at 100 and 30 Pa
##        (yade_scripts/tables/low_pressure.table, about an hour of one job); rows done skipped
sim-low-pressure:
	$(MAKE) batch TABLE=yade_scripts/tables/low_pressure.table

## cohesion-vs-stress: the cohesion the periodic cell measures at S = 20 % from 30 Pa to 10 kPa
##        (results/cohesion_vs_stress.csv, figures/cohesion_vs_stress.png) and the curve c(p)
##        the collapse solver takes (results/cohesion_curve.json), from the committed runs, seconds
cohesion-vs-stress:
	$(PYTHON) -m postprocess.low_pressure

## campaign-status: rows done, started and to do per batch table, and the wall time spent
campaign-status:
	$(PYTHON) -m postprocess.campaign_status

## campaign-fig11, campaign-fig12, campaign-fig13, campaign-true3d, campaign-periodic: run the
##        simulations of a figure's table (yade_scripts/tables/<name>.table); rows done are skipped
campaign-fig11 campaign-fig12 campaign-fig13 campaign-true3d:
	$(MAKE) batch TABLE=yade_scripts/tables/$(@:campaign-%=%).table
campaign-periodic:
	$(MAKE) batch TABLE=yade_scripts/tables/periodic_sweep.table

## fig11, fig12, fig13: Figs 11-13 from results/fig1N.csv, seconds
fig11 fig12 fig13:
	$(PYTHON) -m postprocess.$@

## true3d: the paper's n_z = 1 cell beside n_z = 5 (tau/sigma, viscosity, ratio, claims), from
##         results/true3d.csv, seconds
true3d:
	$(PYTHON) -m postprocess.true3d

## sim-true3d: run the true-3D table, then rebuild its CSVs, claims and figure
sim-true3d: campaign-true3d
	$(PYTHON) -m postprocess.true3d --collect

## true3d-packing: which state the paper's protocol selects in the n_z = 5 cell (lattice against
##         disordered starts; results/true3d_packing.csv, .md) from the committed runs, seconds
true3d-packing:
	$(PYTHON) -m postprocess.true3d_packing

## sim-true3d-packing: run yade_scripts/tables/true3d_packing.table (about 5.5 h of one job),
##         then true3d-packing
sim-true3d-packing:
	$(MAKE) batch TABLE=yade_scripts/tables/true3d_packing.table
	$(PYTHON) -m postprocess.true3d_packing

## sim-fig11, sim-fig12, sim-fig13: run a figure's campaign, then rebuild its CSV and figure
sim-fig11 sim-fig12 sim-fig13:
	$(MAKE) campaign-$(@:sim-%=%)
	$(PYTHON) -m postprocess.$(@:sim-%=%) --collect

## table3: Table 3 fits (with 95 % intervals, beside the paper's) and results/rheology.json,
##         from results/fig13.csv
table3:
	$(PYTHON) -m postprocess.table3

## stress-collapse: residuals of the three forms of Table 3 with every normal stress pooled,
##         and the power law per stress, from results/fig11.csv and fig13.csv
stress-collapse:
	$(PYTHON) -m postprocess.stress_collapse

## stiffness-check: results/stiffness_check.csv, gravity or grain stiffness behind the dry
##         friction's fall with sigma (runs: make batch TABLE=yade_scripts/tables/stiffness_check.table)
stiffness-check:
	$(PYTHON) -m postprocess.stiffness_check

## seed-scatter: results/seed_scatter.csv, the spread between seeds at the points run with
##         several (runs: make batch TABLE=yade_scripts/tables/seed_check.table) against one
##         run's error bar
seed-scatter:
	$(PYTHON) -m postprocess.seed_scatter

## long-strain: long runs (strain 10) beside the standard runs they repeat, Figs 12-13 and
##         Table 3 with them in place (runs: make batch TABLE=yade_scripts/tables/fig13_long.table
##         and long_strain_check.table), from the run folders and results/fig12-13.csv
long-strain:
	$(PYTHON) -m postprocess.long_strain

## claims: results/claims.md, the paper's claims checked against results/fig11-13.csv (and
##         fig12_long/fig13_long.csv, seed_runs.csv: make long-strain seed-scatter first)
claims:
	$(PYTHON) -m postprocess.claims_report

## fig-cells: wall-driven against wall-free cell, from results/periodic_sweep.csv and
##        results/cell_comparison.csv, seconds
fig-cells:
	$(PYTHON) -m postprocess.cells

## sim-fig-cells: run the periodic sweep, then rebuild the comparison CSVs, fits, claims, figure
sim-fig-cells: campaign-periodic
	$(PYTHON) -m postprocess.cells --collect

## fig6: Fig. 6, saturation against half filling angle, and F_cap, rupture distance against S
fig6:
	$(PYTHON) -m postprocess.fig6

## bench-contact: particle-steps per second of one periodic assembly, dry and at S = 10 %
bench-contact:
	$(PYTHON) bench/bench_contact.py

include isph_fenicsx/targets.mk

# --- DEM column collapse (yade_scripts/column_collapse.py, docs/dem_collapse.md) -----------------
COLLAPSE_DEM_TABLE = yade_scripts/collapse/collapse_dem.table
# Debian's YADE, named: yade-batch would otherwise look for it under YADE_PREFIX, which names
# the compiled wet law's prefix (a library, no executable)
YADE ?= /usr/bin/yade-double
.PHONY: sim-collapse-dem sim-fig17-dem collapse-dem-quick

## sim-collapse-dem: the 15 DEM column collapses of yade_scripts/collapse/collapse_dem.table
##        (a = 0.5, 1, 2 x dry, S = 10, 20, 30 %, saturated; L0 = 40 d) with yade-batch, JOBS at
##        a time, into runs/collapse_dem/<run id>/ (logs in runs/collapse_dem/logs/); rows done
##        are skipped, interrupted rows resume; a day or more (a dry a = 0.5 row: about 40 min
##        of one core, an a = 2 row eight times that); the pendular rows take the compiled
##        wet law: build it and export YADE_PREFIX first (capillary_law/plugin/README.md);
##        [LINES=11,12,16-18]: only those lines of the table (yade-batch's line numbers; only
##        they need to be runnable here)
sim-collapse-dem:
	$(PYTHON) -m yade_scripts.column_collapse --check-table $(COLLAPSE_DEM_TABLE) \
	  $(if $(LINES),--lines $(LINES))
	mkdir -p runs/collapse_dem/logs
	yade-batch -j $(JOBS) --job-threads 1 --disable-pynotify --executable $(YADE) \
	  $(if $(LINES),--lines $(LINES)) \
	  --log 'runs/collapse_dem/logs/@.log' $(COLLAPSE_DEM_TABLE) yade_scripts/column_collapse.py

## sim-fig17-dem: the paper's Fig. 17 in DEM, the five trapezoids of yade_scripts/collapse/
##        fig17_dem.table (dry, S = 10, 20, 30 %, saturated; base 40 d, crest and height 20 d),
##        as sim-collapse-dem runs its table; about 20 min of one core a dry row
sim-fig17-dem:
	$(MAKE) sim-collapse-dem COLLAPSE_DEM_TABLE=yade_scripts/collapse/fig17_dem.table

## collapse-dem-quick: a tiny dry DEM column collapse (L0 = 6 d, a = 1, stopped 2 tau after
##        release) end to end, into runs/collapse_dem_quick/, about a minute
collapse-dem-quick:
	rm -rf runs/collapse_dem_quick
	$(PYTHON) -m yade_scripts.column_collapse --aspect-ratio 1 --column-length-d 6 \
	  --dt-safety 0.5 --max-time-tau 2 --out-dir runs/collapse_dem_quick
