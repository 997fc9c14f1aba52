include: bases/good_wiper.yaml
