# Whether the acceleration refund need last (docs/results.md, "Against the targets"):
# the refunded MTHRL-HS (mthrl_hs_refund.yaml) brakes where the shaped one does not, but it pays
# R_c's whole charge for its acceleration at scoring, where the refund is gone (R_c of the
# acceleration -7.41 against the rule reference's -3.82 at seed 0). A refund that falls linearly
# to 0 over the training (shaping.acceleration_refund_fade, docs/runner.md) teaches braking early
# and trains on the paper's charge late. With refund.yaml's protocol (the tuning seeds 10 and
# 11, 500 episodes, validated every 50), whose refund0.4 runs are these runs unfaded:
#   fade500   the refund is 0 by the last episode
#   fade1000  half of it is left by the last episode (0.2)
#
#   mthrl sweep configs/sweeps/refund_fade.yaml --out results/refund_fade
set: [runner.episodes=500, runner.eval_every=50]
eval: {episodes: 20, seed_base: 1000000, best: true}
configs: [../mthrl_hs_refund.yaml]
seeds: [10, 11]
variants:
  fade500: [shaping.acceleration_refund_fade=500]
  fade1000: [shaping.acceleration_refund_fade=1000]
