include: bases/good_wiper.yaml
sensor: ideal
