# A diagnostic of the P-AC (pac) critic, not a tuning of one method (docs/results.md, "The P-AC
# critic overestimates"): in the faithful runs the high level's Q rises far above the bound that
# its rewards allow (r_h <= 1 per decision, gamma 0.95: Q <= 20), to about 140 in MTHRL-H and
# 1,500 in RL-PTA, whose driving then collapses. Three standard remedies, each alone, on the
# tuning seed 10, 300 training episodes, validated every 50 (the progress.csv column
# high.actor_loss is minus the sum of the options' Q):
#   base     as configured
#   huber    the Huber critic loss instead of MSE
#   tau1e-3  Polyak rate 0.001 instead of 0.005 (slower target networks)
#   lr3e-5   critic learning rate 3e-5 instead of 1e-4
#
#   mthrl sweep configs/sweeps/pac_stability.yaml --out results/pac_stability
set: [runner.episodes=300, runner.eval_every=50]
eval: {episodes: 10, seed_base: 1000000}
configs: [../mthrl_h.yaml, ../rl_pta.yaml]
seeds: [10]
variants:
  base: []
  huber: [high.loss=huber]
  tau1e-3: [high.target.tau=0.001]
  lr3e-5: [high.critic.lr=3e-5]
