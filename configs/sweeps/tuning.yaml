# Tuning, the same effort for every method (docs/results.md, "Tuning"): four runs each on the
# tuning seed 10 (never one of the seeds 0-4 of configs/sweeps/table2.yaml), 500 training
# episodes, validated every 50 episodes on the validation seeds (disjoint from the test seeds):
#   base     the method's config as it is (the paper's and the prototype's values)
#   lr_x3    every learning rate of its learned levels (and its decay's end) times 3: the faithful
#            TD3 low levels (actor rate 1e-5) never learn to use the acceleration (Fig. 4)
#   tau1e-3  the Polyak rate of every target network 0.001 instead of 0.005: the diagnostic of
#            configs/sweeps/pac_stability.yaml found the P-AC critic's Q far above what its
#            rewards allow at 0.005, and near it at 0.001
#   gamma0.99 every discount of the learned levels 0.99 instead of the prototype's 0.95: at 0.95
#            a low level deciding every 0.1 s looks about 2 s ahead (1 / (1 - gamma) steps),
#            less than braking for a slower leader needs, and every learned controller of the
#            faithful runs holds its acceleration at about 0 (docs/results.md)
# PPO has no target networks: instead of tau1e-3 it runs lr_div3 (the learning rate divided by 3).
# MTHRL-HS spends three runs on the risk weight of R_s (Eq. 20), the term that keeps the
# paper's 5 from learning to drive (plugins/safety/apf/README.md): 5 (base), 1 and 0.2; its
# fourth run is the best of these (1) with every discount 0.99 (R_c charges 5 per m/s of speed
# change, which the efficiency term pays back only after about 9 s, far beyond a 0.95 horizon:
# docs/results.md). Its learning rates are MTHRL-H's (the same learner). A
# method's pick is the run with the highest mean validation TR over its last three validations
# (episodes 400-500). The runs' test (20 episodes) is on seeds 1,000,000 and up, far from the
# test seeds 0-99 of the tables, and no pick reads it.
#
#   mthrl sweep configs/sweeps/tuning.yaml --out results/tuning
set: [runner.episodes=500, runner.eval_every=50]
eval: {episodes: 20, seed_base: 1000000}
runs:
  - {config: ../mthrl_hs.yaml, seed: 10, name: mthrl_hs-base}
  - {config: ../mthrl_hs.yaml, seed: 10, name: mthrl_hs-risk1, set: [safety.risk_weight=1]}
  - {config: ../mthrl_hs.yaml, seed: 10, name: mthrl_hs-risk0.2, set: [safety.risk_weight=0.2]}
  - config: ../mthrl_hs.yaml
    seed: 10
    name: mthrl_hs-risk1-gamma0.99
    set: [safety.risk_weight=1, high.gamma=0.99, low.gamma=0.99]

  - {config: ../mthrl_h.yaml, seed: 10, name: mthrl_h-base}
  - config: ../mthrl_h.yaml
    seed: 10
    name: mthrl_h-lr_x3
    set: [high.actor.lr=3e-4, high.critic.lr=3e-4, low.actor.lr=3e-5, low.actor.lr_final=7.5e-6,
          low.critic.lr=3e-4, low.critic.lr_final=7.5e-5]
  - {config: ../mthrl_h.yaml, seed: 10, name: mthrl_h-tau1e-3, set: [high.target.tau=0.001, low.target.tau=0.001]}
  - {config: ../mthrl_h.yaml, seed: 10, name: mthrl_h-gamma0.99, set: [high.gamma=0.99, low.gamma=0.99]}

  - {config: ../rl_pta.yaml, seed: 10, name: rl_pta-base}
  - {config: ../rl_pta.yaml, seed: 10, name: rl_pta-lr_x3, set: [high.actor.lr=3e-4, high.critic.lr=3e-4]}
  - {config: ../rl_pta.yaml, seed: 10, name: rl_pta-tau1e-3, set: [high.target.tau=0.001]}
  - {config: ../rl_pta.yaml, seed: 10, name: rl_pta-gamma0.99, set: [high.gamma=0.99]}

  - {config: ../skill_critic.yaml, seed: 10, name: skill_critic-base}
  - config: ../skill_critic.yaml
    seed: 10
    name: skill_critic-lr_x3
    set: [high.actor.lr=9e-4, high.critic.lr=9e-4, low.actor.lr=3e-5, low.actor.lr_final=7.5e-6,
          low.critic.lr=3e-4, low.critic.lr_final=7.5e-5]
  - {config: ../skill_critic.yaml, seed: 10, name: skill_critic-tau1e-3, set: [high.target.tau=0.001, low.target.tau=0.001]}
  - {config: ../skill_critic.yaml, seed: 10, name: skill_critic-gamma0.99, set: [high.gamma=0.99, low.gamma=0.99]}

  - {config: ../mhrl_i.yaml, seed: 10, name: mhrl_i-base}
  - config: ../mhrl_i.yaml
    seed: 10
    name: mhrl_i-lr_x3
    set: [high.q.lr=3e-4, low.actor.lr=3e-5, low.actor.lr_final=7.5e-6, low.critic.lr=3e-4,
          low.critic.lr_final=7.5e-5]
  - {config: ../mhrl_i.yaml, seed: 10, name: mhrl_i-tau1e-3, set: [high.target.tau=0.001, low.target.tau=0.001]}
  - {config: ../mhrl_i.yaml, seed: 10, name: mhrl_i-gamma0.99, set: [high.gamma=0.99, low.gamma=0.99]}

  - {config: ../class_hrl.yaml, seed: 10, name: class_hrl-base}
  - config: ../class_hrl.yaml
    seed: 10
    name: class_hrl-lr_x3
    set: [high.q.lr=3e-4, low.actor.lr=3e-5, low.actor.lr_final=7.5e-6, low.critic.lr=3e-4,
          low.critic.lr_final=7.5e-5]
  - {config: ../class_hrl.yaml, seed: 10, name: class_hrl-tau1e-3, set: [high.target.tau=0.001, low.target.tau=0.001]}
  - {config: ../class_hrl.yaml, seed: 10, name: class_hrl-gamma0.99, set: [high.gamma=0.99, low.gamma=0.99]}

  - {config: ../gen_h_rl.yaml, seed: 10, name: gen_h_rl-base}
  - {config: ../gen_h_rl.yaml, seed: 10, name: gen_h_rl-lr_x3, set: [high.q.lr=3e-4]}
  - {config: ../gen_h_rl.yaml, seed: 10, name: gen_h_rl-tau1e-3, set: [high.target.tau=0.001]}
  - {config: ../gen_h_rl.yaml, seed: 10, name: gen_h_rl-gamma0.99, set: [high.gamma=0.99]}

  - {config: ../ppo.yaml, seed: 10, name: ppo-base}
  - {config: ../ppo.yaml, seed: 10, name: ppo-lr_x3, set: [low.optimizer.lr=1.2e-3]}
  - {config: ../ppo.yaml, seed: 10, name: ppo-lr_div3, set: [low.optimizer.lr=1.333e-4]}
  - {config: ../ppo.yaml, seed: 10, name: ppo-gamma0.99, set: [low.gamma=0.99]}
