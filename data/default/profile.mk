# default profile (what `make all` runs): the paper's systems, every case sampled in
# its own measured steady state (PROTOCOL=steady: one spin-up per case, members
# branched from it; run-length.mk), 10 members per case, so that every standard error
# has 9 degrees of freedom. Four of the paper's seven angles, spanning its range: the
# inclined spin-ups dominate the cost (22.5 deg alone takes ~1300 time units).
OUTLETS := 6 7 8
ANGLES := 19.5 20.5 21.5 22.5
BIN_RUNS := 10
INCLINE_RUNS := 10
RUN_LENGTH := data/default/run-length.mk
