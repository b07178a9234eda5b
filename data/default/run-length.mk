# Run length of the default profile, as overrides of the configs' run block (which
# hold the paper's protocol: 1e6 steps, sampling from t = 50). Half the paper's run:
# 5e5 steps (t = 50), sampling from t = 25; the bin's discharge is steady from t ~ 20
# (measured on the default system, README). The member runs depend on this file.
RUN_SET := --set run.steps=500000 --set run.sample_start_time=25
