# Run lengths of the default profile, as overrides of the configs' run block (which
# holds the paper's protocol: 1e6 steps, sampling from t = 50, used as it is by
# PROTOCOL=literal). The spin-ups and members depend on this file.
#
# Spin-up caps: run.steps bounds a spin-up that never becomes steady. The bin fills
# become steady at t = 20 (the first window judged); the inclined layers by the drift
# and the remaining approach of the configs' steady block, 22.5 deg after its flow is
# extrapolated at t = 600. The caps, t = 200 and 2000, leave room for a stricter limit.
BIN_SPINUP_SET := --set run.steps=2000000
INCLINE_SPINUP_SET := --set run.steps=20000000
# Members, counted from the spin-up's state: a decorrelation time (run.sample_start_time),
# then the sampling window: bin 10 + 8, incline 10 + 15 time units. A bin fill judged
# steady at t = 20 still discharges 0.9 % above where it settles from t = 30 (bench/
# README.md, "Cheaper bin fills"), so its member waits 10 (its correlation times are ~0.5).
BIN_MEMBER_SET := --set run.steps=180000 --set run.sample_start_time=10
INCLINE_MEMBER_SET := --set run.steps=250000 --set run.sample_start_time=10
# PROTOCOL=literal: the configs' own run block, the paper's protocol.
LITERAL_SET :=
