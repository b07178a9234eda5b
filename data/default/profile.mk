# default profile (what `make all` runs): the paper's systems and run protocol
# (1e6 steps, sampling from t = 50), fewer members per case, at least 2 so that
# standard errors exist (DESIGN Sec. 1).
OUTLETS := 6 7 8
ANGLES := 19.5 20.0 20.5 21.0 21.5 22.0 22.5
BIN_RUNS := 2
INCLINE_RUNS := 2
