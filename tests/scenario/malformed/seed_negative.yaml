include: bases/good_wiper.yaml
seed: -1
