# Continuum collapse check (Section 4.2, Figs 15-17): included from the top Makefile.
# PYTHON and PYTHONPATH come from the top Makefile; the fallbacks let this file run alone.
PYTHON ?= /usr/bin/python3
ISPH = $(PYTHON) -m isph_fenicsx
ISPH_NICE = OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 nice -n 10 $(ISPH)

.PHONY: fig15 fig17 sim-fig15 sim-fig17 demo-collapse bench-collapse collapse-dem-vs-continuum \
	collapse-runout-law fig-collapse-dem collapse-dem-law-scan fig-collapse-dem-law-scan \
	collapse-dem-cohesion-curve

## fig15: Fig. 15 (dry column against the experiment) from results/fig15*.csv, seconds
fig15:
	$(ISPH) plot-fig15

## fig17: Fig. 17 (trapezoid, dry to saturated) from results/fig17*.csv, seconds
fig17:
	$(ISPH) plot-fig17

## sim-fig15: rerun the Fig. 15 collapse (about 5 min on one core), then the figure
sim-fig15:
	$(ISPH_NICE) sim-fig15

## sim-fig17: rerun the five Fig. 17 collapses (about 15 min on one core), then the figure
sim-fig17:
	$(ISPH_NICE) sim-fig17

## collapse-dem-vs-continuum: every finished DEM collapse (runs/collapse_dem/, make
##        sim-collapse-dem) beside the same column in the continuum solver with the law of
##        results/rheology.json; results/collapse_dem_vs_continuum*.csv and the figure; a column
##        already run by the present sources is read back (RERUN=1: run them all)
collapse-dem-vs-continuum:
	$(ISPH_NICE) sim-dem-comparison $(if $(RERUN),--rerun)

## collapse-runout-law: the dry columns' runout law X = lam a^alpha refitted from the committed
##        results/collapse_dem_vs_continuum.csv into results/collapse_runout_law.csv, seconds
collapse-runout-law:
	$(ISPH) runout-law

## fig-collapse-dem: the DEM-continuum figure from results/collapse_dem_vs_continuum*.csv, seconds
fig-collapse-dem:
	$(ISPH) plot-dem-comparison

## collapse-dem-law-scan: the wet a = 2, S = 20 % DEM column (the one that fails) beside its
##        continuum twin with the law as fitted, other cohesions and tensile strengths (the
##        Drucker-Prager apex, Rumpf's stress, 100 Pa); results/collapse_dem_law_scan.csv and the
##        figure; about an hour of one core the first time, variants already run are read back
##        (RERUN=1: run them all)
LAW_SCAN_RUN = runs/collapse_dem/a2_S0.2_L40d_W4d_seed1_plugin
collapse-dem-law-scan:
	$(ISPH_NICE) sim-dem-law-scan --dem-run $(LAW_SCAN_RUN) --cohesions 200,180,160,120,80,40 \
	  --tensile-strengths apex,rumpf,100 $(if $(RERUN),--rerun)

## collapse-dem-cohesion-curve: the same column beside its twin with the law as fitted and with
##        the cohesion the periodic cell measured below P* = 2, c(p) (results/cohesion_curve.json:
##        make cohesion-vs-stress): results/collapse_dem_law_scan_cohesion_curve.csv and its
##        figure; then the wet a = 1.5 and a = 1 columns (they stand in DEM) the same way,
##        ..._cohesion_curve_a1.5.csv, _a1.csv; about 25 min of one core (RERUN=1: run all again)
CURVE_RUNS = runs/collapse_dem/a1.5_S0.2_L40d_W4d_seed1_plugin runs/collapse_dem/a1_S0.2_L40d_W4d_seed1_plugin
collapse-dem-cohesion-curve:
	$(ISPH_NICE) sim-dem-law-scan --dem-run $(LAW_SCAN_RUN) \
	  --cohesion-curve results/cohesion_curve.json --tag _cohesion_curve $(if $(RERUN),--rerun)
	for run in $(CURVE_RUNS); do \
	  tag=$$(basename $$run | sed 's/_S0.2_.*//'); \
	  $(ISPH_NICE) sim-dem-law-scan --dem-run $$run --cohesion-curve results/cohesion_curve.json \
	    --tag _cohesion_curve_$$tag $(if $(RERUN),--rerun) || exit 1; \
	done

## fig-collapse-dem-law-scan: the law scan's figure from results/collapse_dem_law_scan.csv, seconds
fig-collapse-dem-law-scan:
	$(ISPH) plot-dem-law-scan

## demo-collapse: a coarse, short Fig. 15 collapse end to end (about a minute)
demo-collapse:
	$(ISPH) demo

## bench-collapse: wall time of the Fig. 15 run on 1 and 2 MPI ranks, and runout at t = 0.24 s
## on three meshes (isph_fenicsx/BENCHMARKS.md lists the commands and the numbers)
bench-collapse:
	$(ISPH_NICE) run --case fig15 --id bench_np1
	OMP_NUM_THREADS=1 nice -n 10 mpirun -n 2 $(ISPH) run --case fig15 --id bench_np2
	$(ISPH_NICE) sim-fig15 --cells-per-metre 150 --tag _n150
	$(ISPH_NICE) sim-fig15 --cells-per-metre 350 --tag _n350
