# data/chamber.mk: the valve in the paper's test chamber, a study of its
# flow under the four pressure scenarios.  GNU make, from the repository
# root:
#
#   make -f data/chamber.mk                      # everything, GRID=32 into chamber-32/
#   make chamber GRID=64 OUT=study64             # the same through the top Makefile
#   make -f data/chamber.mk normal               # one scenario's outputs
#   make -f data/chamber.mk -j4 THREADS=1        # the four runs side by side (on a
#                                                # 2-core machine one at a time is faster)
#   make -f data/chamber.mk PARAM=tree_scale=1.0 # a design coefficient changed
#   make -f data/chamber.mk GRID=64              # the paper's coarse grid, its edge change
#   make -f data/chamber.mk GRID=64 EDGES=none OUT=chamber-64-none
#                                                # the same without it (the unadjusted valve)
#   make -f data/chamber.mk GRID=32 EDGES=paper OUT=chamber-32-edge
#                                                # the edge change on another grid
#   make -f data/chamber.mk GRID=64 PARTITION=points OUT=chamber-64-points
#                                                # the partition as the paper's points
#   make -f data/chamber.mk help                 # this text
#
# Variables:
#   OUT        the study's directory (default chamber-GRID).
#   GRID       32, 48, 64 or 128 (16: a test size): the grid GRID x GRID x
#              2 GRID of the box [-3,3]^2 x [-9,3] cm, h = 6/GRID; the valve
#              has N = 4 GRID ring points (rounded up to a power of two, as
#              mv-mesh needs: 256 for GRID=48) and is remeshed with
#              mv-remesh --dx h.  A beat (0.8 s) takes about 3 minutes at 32
#              on two quiet cores, 34 minutes at 64 and 35 h at 128 with
#              the paper's dt (PARTITION=points: 5 min, 61 min, 46 h;
#              bench/results/chamber-speed.txt).
#   EDGES      paper or none: the paper's coarse-grid change to the valve,
#              or none.  paper is one edge-connector row at each
#              commissure with alpha_edge = 0.25 (mv-mesh -P edge_rows=1
#              -P alpha_edge=0.25, before PARAM): at a coarse h the
#              kernel's width closes part of the orifice, and the paper
#              (section "Convergence" under "Fluid-structure interaction")
#              opened it so to get the fine grid's flows at dx = 9.375e-2
#              cm, GRID=64 here.  Default paper at GRID=64, none at the
#              others (GRID=128 is the paper's fine grid, N = 512, without
#              it).  The valve's history (mv-info) records the mv-mesh -P.
#   PARTITION  wall or points: how the partition acts on the fluid
#              (mv-scene(5) key partition).  wall (the default) keeps its
#              target springs on the grid nodes they spread to, which
#              makes a step about half as dear at GRID=64; points steps
#              its points like the valve's, as the paper's run did.  The
#              two are measured side by side in
#              bench/results/chamber-partition.txt.
#   SCENARIOS  the pressure scenarios (default normal low high
#              no-atrial-systole; data/pressure/NAME.txt).
#   BEATS      beats for every scenario; BEATS_NAME for one (BEATS_normal=4).
#              Default 3 for normal, 2 for the others.  The first beat
#              starts from rest and is left out of the summary row.
#   PARAMS     the design parameter file (mv-mesh --params), default
#              data/params/default.txt.
#   PARAM      coefficient overrides key=value ..., each passed as mv-mesh -P.
#   SET        further mv-ibsim options, e.g. SET='-S dt_factor=10'.
#   THREADS    mv-ibsim -j (default: all cores).  Not a setting of the run:
#              changing it reruns nothing.
#   FRAMES     snapshots of the structure in the last beat (default 40, one
#              every 20 ms; about 23 MB each at GRID=32, 4 times that per
#              doubling); also the checkpoint cadence.
#   MIDSYSTOLE the mid-systole picture's time into the last beat (0.65 s).
#   PERIOD     the beat length, s (0.8, the drives' period).  Smaller only
#              to try the make file at a tiny size: the drives stay 0.8 s,
#              but the runs, mv-flux's beats and the pictures use PERIOD.
#   MVBIN      where the programs are (bin).
#
# Per scenario, OUT/NAME/:
#   flow.txt              the series of mv-ibsim (t, dp, Q, Q_plane, leak, ...)
#   flux.txt              mv-flux's per-beat table, the first beat left out
#                         of the summary row (all)
#   slices.txt            the volume in each eighth of a beat, 0.1 s (mv-flux
#                         --slices): early filling, diastasis, atrial kick,
#                         closure
#   change.txt            the beat-to-beat change of flux.txt's total,
#                         positive, negative and systolic volumes (ml) and
#                         Qmax (ml/s), each beat against the one before
#   flow.png              flow and cumulative flow (mv-flux --plot)
#   valve-peak.png        the valve at peak filling (the snapshot nearest
#                         the largest Q of the last beat)
#   valve-midsystole.png  the valve at mid-systole
#   frames/               the snapshots of the last beat, run_valve.pvd for
#                         ParaView
#   run.log, run.ckpt     mv-ibsim's notes; the last checkpoint
# and OUT/valve.mv, OUT/drive-NAME.txt, OUT/summary.txt (the summary row of
# every table).
#
# Targets: all (default), valve, drives, runs, tables, plots, pictures,
# summary, NAME (one scenario), help, clean (removes OUT, runs included).
#
# Dependencies: the valve on PARAMS, PARAM, EDGES, GRID; the drives on the pressure
# points only; a run on the valve, its drive and its settings (BEATS,
# PERIOD, FRAMES, SET); tables, plots and pictures on the run.  Settings
# are recorded in OUT/valve.opts and OUT/NAME/run.opts, rewritten only when
# they change, so a changed variable reruns what depends on it.  The
# programs are not dependencies: a rebuilt bin/ reruns nothing (make clean
# or touch OUT/valve.opts to force it).
#
# A run killed (Ctrl-C, kill) leaves its checkpoint; make again continues
# it from there (scripts/chamber-run.sh), unless its inputs changed.

.DEFAULT_GOAL := all
MVBIN      ?= bin
GRID       ?= 32
OUT        ?= chamber-$(GRID)
SCENARIOS  ?= normal low high no-atrial-systole
PARAMS     ?= data/params/default.txt
PARAM      ?=
SET        ?=
THREADS    ?=
FRAMES     ?= 40
MIDSYSTOLE ?= 0.65
PERIOD     ?= 0.8
EDGES      ?= $(if $(filter 64,$(GRID)),paper,none)
PARTITION  ?= wall

N_16 = 64
N_32 = 128
N_48 = 256
N_64 = 256
N_128 = 512
DX_16 = 0.375
DX_32 = 0.1875
DX_48 = 0.125
DX_64 = 0.09375
DX_128 = 0.046875
N  = $(N_$(GRID))
DX = $(DX_$(GRID))
ifeq ($(N),)
$(error GRID=$(GRID): expected 32, 48, 64 or 128 (or 16, a test size))
endif
$(foreach s,$(SCENARIOS),$(if $(wildcard data/pressure/$s.txt),,\
  $(error SCENARIOS: '$s' is not a scenario of data/pressure/ ($(notdir $(basename $(wildcard data/pressure/*.txt)))))))
ifeq ($(filter paper none,$(EDGES)),)
$(error EDGES=$(EDGES): expected paper (the paper's coarse-grid edge connectors) or none)
endif
ifeq ($(filter wall points,$(PARTITION)),)
$(error PARTITION=$(PARTITION): expected wall (the partition on the grid) or points (the paper's))
endif
ifeq ($(wildcard $(PARAMS)),)
$(error PARAMS=$(PARAMS): no such file)
endif
ifeq ($(strip $(SCENARIOS)),)
$(error SCENARIOS is empty)
endif

# the design overrides: the edge change, then PARAM (which wins)
EDGE_PARAM_paper = edge_rows=1 alpha_edge=0.25
EDGE_PARAM_none  =
MESH_PARAM = $(strip $(EDGE_PARAM_$(EDGES)) $(PARAM))

# beats NAME: BEATS_NAME, else BEATS, else 3 for normal and 2 for the others
beats = $(or $(BEATS_$1),$(BEATS),$(if $(filter normal,$1),3,2))
ibsim_opts = -S n=$(GRID),$(GRID),$(shell echo $$(($(GRID) * 2))) -S partition=$(PARTITION) $(SET)

# stamp FILE,TEXT: FILE holds TEXT, rewritten (so made newer) only when TEXT
# changed.  Done as the make file is read, so that a second make (and make
# -q) sees nothing to do when no setting changed; under make -n or -q
# nothing is written and a changed stamp is only marked out of date.  Not
# for help and clean alone.
sq = '$(subst ','\'',$1)'
dry := $(findstring n,$(firstword -$(MAKEFLAGS)))$(findstring q,$(firstword -$(MAKEFLAGS)))
changed = $(shell printf '%s\n' $(call sq,$2) | cmp -s - $1 2>/dev/null || echo yes)
stamp = $(if $(call changed,$1,$2),$(if $(dry),$(eval $1: FORCE ; @echo $1: a setting changed),$(shell mkdir -p $(dir $1) && \
  printf '%s\n' $(call sq,$2) >$1.new && mv -f $1.new $1)))
ifneq ($(if $(MAKECMDGOALS),$(filter-out help clean,$(MAKECMDGOALS)),all),)
$(call stamp,$(OUT)/valve.opts,N=$(N) DX=$(DX) PARAMS=$(PARAMS) PARAM=$(MESH_PARAM))
$(foreach s,$(SCENARIOS),$(call stamp,$(OUT)/$s/run.opts,BEATS=$(call beats,$s) PERIOD=$(PERIOD) FRAMES=$(FRAMES) GRID=$(GRID) PARTITION=$(PARTITION) SET=$(SET)))
endif

VALVE    = $(OUT)/valve.mv
DRIVES   = $(SCENARIOS:%=$(OUT)/drive-%.txt)
RUNS     = $(SCENARIOS:%=$(OUT)/%/flow.txt)
TABLES   = $(SCENARIOS:%=$(OUT)/%/flux.txt)
SLICES   = $(SCENARIOS:%=$(OUT)/%/slices.txt)
CHANGES  = $(SCENARIOS:%=$(OUT)/%/change.txt)
PLOTS    = $(SCENARIOS:%=$(OUT)/%/flow.png)
PICTURES = $(SCENARIOS:%=$(OUT)/%/valve-peak.png) $(if $(filter -,$(MIDSYSTOLE)),,$(SCENARIOS:%=$(OUT)/%/valve-midsystole.png))

all: $(VALVE) $(DRIVES) $(RUNS) $(TABLES) $(SLICES) $(CHANGES) $(PLOTS) $(PICTURES) $(OUT)/summary.txt
valve: $(VALVE)
drives: $(DRIVES)
runs: $(RUNS)
tables: $(TABLES) $(SLICES) $(CHANGES)
plots: $(PLOTS)
pictures: $(PICTURES)
summary: $(OUT)/summary.txt
$(SCENARIOS): %: $(OUT)/%/flux.txt $(OUT)/%/slices.txt $(OUT)/%/change.txt $(OUT)/%/flow.png $(OUT)/%/valve-peak.png \
  $(if $(filter -,$(MIDSYSTOLE)),,$(OUT)/%/valve-midsystole.png)

# The valve of the README's pipeline, remeshed for the grid, with the
# chamber's partition.  A stage that fails cuts the stream short, and the
# next stage stops on the missing 'end' line, so the pipeline fails too.
$(VALVE): $(PARAMS) $(OUT)/valve.opts
	$(MVBIN)/mv-ring -N $(N) | $(MVBIN)/mv-mesh --params $(PARAMS) $(addprefix -P ,$(MESH_PARAM)) | \
	  $(MVBIN)/mv-equilibrium -q | $(MVBIN)/mv-constitute -q | $(MVBIN)/mv-remesh -q --dx $(DX) | \
	  $(MVBIN)/mv-thicken -q --partition >$@.tmp
	mv $@.tmp $@

$(OUT)/drive-%.txt: data/pressure/%.txt
	$(MVBIN)/mv-pressure --scenario $* --coefficients >$@.tmp
	mv $@.tmp $@

$(OUT)/%/flow.txt: $(VALVE) $(OUT)/drive-%.txt $(OUT)/%/run.opts
	MVBIN=$(MVBIN) sh scripts/chamber-run.sh $(OUT)/$* $(VALVE) $(OUT)/drive-$*.txt \
	  $(call beats,$*) $(PERIOD) $(FRAMES) $(ibsim_opts) $(if $(THREADS),-j $(THREADS))

# mv-flux's beats of scenario NAME: the first left out of the summary when there are more
flux_beats = --period $(PERIOD) $(if $(filter 1,$(call beats,$1)),,--skip-first)

$(OUT)/%/flux.txt: $(OUT)/%/flow.txt
	$(MVBIN)/mv-flux $(call flux_beats,$*) $< >$@.tmp
	mv $@.tmp $@

$(OUT)/%/slices.txt: $(OUT)/%/flow.txt
	$(MVBIN)/mv-flux $(call flux_beats,$*) --slices $(shell awk 'BEGIN { print $(PERIOD) / 8 }') $< >$@.tmp
	mv $@.tmp $@

# beat k's columns 4-7 (volumes) and 9 (Qmax) less beat k-1's, whole beats only
$(OUT)/%/change.txt: $(OUT)/%/flux.txt
	awk 'BEGIN { print "# beat-to-beat change of flux.txt: beat k less beat k-1"; \
	  print "# beat dtotal[ml] dpositive[ml] dnegative[ml] dsystolic[ml] dQmax[ml/s]" } \
	  /^# partial/ { exit } $$1 ~ /^[0-9]+$$/ { if (n++) printf "%d %.6g %.6g %.6g %.6g %.6g\n", $$1, \
	  $$4 - t, $$5 - p, $$6 - g, $$7 - y, $$9 - q; t = $$4; p = $$5; g = $$6; y = $$7; q = $$9 }' $< >$@.tmp
	mv $@.tmp $@

$(OUT)/%/flow.png: $(OUT)/%/flow.txt
	$(MVBIN)/mv-flux --period $(PERIOD) --plot $@ $< >/dev/null

$(OUT)/%/valve-peak.png $(OUT)/%/valve-midsystole.png: $(OUT)/%/flow.txt
	MVBIN=$(MVBIN) sh scripts/chamber-frames.sh $(OUT)/$* $(PERIOD) $(MIDSYSTOLE) $*

$(OUT)/summary.txt: $(TABLES)
	awk '/^# *beat/ && !h++ { print "# scenario", substr($$0, 3) } \
	  $$1 == "all" { n = FILENAME; sub(/\/flux\.txt$$/, "", n); sub(/.*\//, "", n); print n, $$0 }' \
	  $(TABLES) >$@.tmp
	mv $@.tmp $@

help:
	@sed -n '1,/^$$/s/^# \{0,1\}//p' data/chamber.mk

clean:
	rm -rf $(OUT)

FORCE:

.PHONY: all valve drives runs tables plots pictures summary help clean FORCE $(SCENARIOS)
.SECONDARY:
.DELETE_ON_ERROR:
.SUFFIXES:
