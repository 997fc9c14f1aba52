include: bases/good_wiper.yaml
name: my run
