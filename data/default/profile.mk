# default profile (what `make all` runs, about an hour on 2 cores): the paper's
# systems, half the paper's run (run-length.mk), fewer members per case, at least 2
# so that standard errors exist (DESIGN Sec. 1).
OUTLETS := 6 7 8
ANGLES := 19.5 20.0 20.5 21.0 21.5 22.0 22.5
BIN_RUNS := 2
INCLINE_RUNS := 2
RUN_LENGTH := data/default/run-length.mk
include $(RUN_LENGTH)
