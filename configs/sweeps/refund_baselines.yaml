# Whether the strongest baseline gains from the training-only terms that MTHRL-HS trains with in
# mthrl_hs_refund.yaml (docs/results.md, "The acceleration refund"): the tuned Skill-Critic
# (skill_critic_tuned.yaml, whose continuous guidance the tracking term follows too) without them
# and with the same three, not tuned again (guidance tracking 1, violation -40, acceleration
# refund 0.4). The protocol of shaping.yaml and refund.yaml: the tuning seeds 10 and 11, 500
# episodes, validated every 50; at seed 10 its run without them is the tuning's
# skill_critic-tau1e-3 run again.
#
#   mthrl sweep configs/sweeps/refund_baselines.yaml --out results/refund_baselines
set: [runner.episodes=500, runner.eval_every=50]
eval: {episodes: 20, seed_base: 1000000}
configs: [../skill_critic_tuned.yaml]
seeds: [10, 11]
variants:
  none: []
  shaped_refund: [shaping.guidance_tracking=1, shaping.violation=-40, shaping.acceleration_refund=0.4]
