# The seed paper's characterisation at 3 m (characterisation_smoke.yaml) swept over the smoke's
# visibility from clear air to blinding, three seeds each: where does the LMS200 stop seeing the
# sheet, and what does it report instead? Shard it with `sistr run smoke_sweep.yaml --shard K/N`.
campaign: smoke-sweep
experiment: characterisation_smoke.yaml
sweep:
  key: obscurant
  values:
    - {type: none}
    - {type: uniform, visibility_m: 200}
    - {type: uniform, visibility_m: 100}
    - {type: uniform, visibility_m: 50}
    - {type: uniform, visibility_m: 30}
    - {type: uniform, visibility_m: 20}
    - {type: uniform, visibility_m: 15}
    - {type: uniform, visibility_m: 10}
    - {type: uniform, visibility_m: 5}
    - {type: uniform, visibility_m: 2}
seeds: [1, 2, 3]
