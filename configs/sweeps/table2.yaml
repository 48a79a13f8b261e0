# The paper's experiment (Table II): the 8 learned methods of Table I x 5 seeds, each trained on
# the paper's budget (parts/paper_runner.yaml: 2,000 episodes) and tested on the paper's protocol
# (100 episodes of at most 100 s at V/C 0.3). Every method at seed k trains with runner.seed k.
#
#   mthrl sweep configs/sweeps/table2.yaml                 # local: one run per core
#   mpirun -n 16 mthrl sweep configs/sweeps/table2.yaml    # Open MPI (docs/cluster.md)
configs:
  - ../mthrl_hs.yaml
  - ../mthrl_h.yaml
  - ../rl_pta.yaml
  - ../skill_critic.yaml
  - ../mhrl_i.yaml
  - ../class_hrl.yaml
  - ../gen_h_rl.yaml
  - ../ppo.yaml
seeds: [0, 1, 2, 3, 4]
eval: {episodes: 100, seed_base: 0}
