# The paper's experiment (Table II): the 8 learned methods of Table I x 5 seeds, each trained on
# the paper's budget (parts/paper_runner.yaml: 2,000 episodes), and the IDM + Stanley rule
# reference; all tested on the paper's protocol (100 episodes of at most 100 s at V/C 0.3). Every
# method at seed k trains with runner.seed k. A method whose tuning (tuning.yaml, on validation
# only) picked other settings than its own also runs as <method>_tuned, next to its faithful row;
# MTHRL-HS also runs as mthrl_hs_shaped, the tuned config with the smallest change to the
# paper's reward that shaping.yaml found, and as mthrl_hs_refund, the shaped config with the
# acceleration refund that refund.yaml picked (training only: TR stays the paper's score).
#
#   mthrl sweep configs/sweeps/table2.yaml --out results/table2     # local: one run per core
#   mpirun -n 16 mthrl sweep configs/sweeps/table2.yaml    # Open MPI (docs/cluster.md)
configs:
  - ../mthrl_hs.yaml
  - ../mthrl_hs_tuned.yaml
  - ../mthrl_hs_shaped.yaml
  - ../mthrl_hs_refund.yaml
  - ../mthrl_h.yaml
  - ../rl_pta.yaml
  - ../skill_critic.yaml
  - ../skill_critic_tuned.yaml
  - ../mhrl_i.yaml
  - ../mhrl_i_tuned.yaml
  - ../class_hrl.yaml
  - ../gen_h_rl.yaml
  - ../gen_h_rl_tuned.yaml
  - ../ppo.yaml
seeds: [0, 1, 2, 3, 4]
# The rule reference: nothing to train (0 episodes) and deterministic, so one run.
runs:
  - {config: ../idm_stanley.yaml, seed: 0, set: [runner.episodes=0], name: idm_stanley}
order: seeds_first  # every method at seed 0, then at seed 1, ...: a part has whole rows
# The test: Table II's protocol, its first 2 episodes kept as traces (mthrl view), and Table III's:
# the same policies, no retraining, on highD-format recordings. Real highD data cannot ship
# (its licence), so the recordings are the highway simulator's, exported at a denser V/C 0.5 than
# training's 0.3 (a synthetic Table III); make them first, from the repository root:
#   mthrl export-highd --out data/highd-synthetic --episodes 8 --duration 60 --vc-ratio 0.5 --seed 7
# With highD access, point env.path at your copy instead (plugins/envs/highd/README.md).
# Every test once more with each run's best-validated model (model-best/, picked on the
# validation seeds only) into test-best[-highd]/ and aggregate-best[-highd].md, beside the final
# model's; runs trained before model-best existed have none and are listed there as missing.
eval:
  episodes: 100
  seed_base: 0
  record: 2
  best: true
  envs:
    highd: {episodes: 100, set: [env.path=data/highd-synthetic]}
