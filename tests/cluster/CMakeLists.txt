# The Slurm path of sweeps (scripts/sweep_slurm.sh) on a one-node cluster
# started on this machine (scripts/local_slurm.sh). Label cluster: excluded
# from the default suite (it installs slurm-wlm and munge and starts daemons);
# run it with `ctest --test-dir build -L cluster` (.ci/run does).
wiper_add_program_test(cluster_slurm_sweep_test LABEL cluster SOURCES slurm_sweep_test.cc LIBS nlohmann_json::nlohmann_json)
