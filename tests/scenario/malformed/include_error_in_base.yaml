include: bases/bad_restitution.yaml
seed: 3
