# Run lengths of the smoke profile (overrides of data/smoke/*.json's run block).
# Spin-ups capped at t = 10, members of 1 + 7 time units from the spin-up's state.
BIN_SPINUP_SET := --set run.steps=100000
INCLINE_SPINUP_SET := --set run.steps=100000
BIN_MEMBER_SET := --set run.steps=80000 --set run.sample_start_time=1
INCLINE_MEMBER_SET := --set run.steps=80000 --set run.sample_start_time=1
# PROTOCOL=literal: the configs' own run block (15 time units from rest, sampled from t = 7).
LITERAL_SET :=
