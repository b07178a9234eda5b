# Run lengths of the paper profile. PROTOCOL=steady: the default profile's spin-ups,
# then members with the paper's sampling window (50 time units) after a
# decorrelation time of 10. PROTOCOL=literal: the configs' own run block, the
# paper's protocol (1e6 steps from rest, sampled from t = 50).
BIN_SPINUP_SET := --set run.steps=2000000
INCLINE_SPINUP_SET := --set run.steps=20000000
BIN_MEMBER_SET := --set run.steps=600000 --set run.sample_start_time=10
INCLINE_MEMBER_SET := --set run.steps=600000 --set run.sample_start_time=10
LITERAL_SET :=
