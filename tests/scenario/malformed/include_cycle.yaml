include: bases/cycle_b.yaml
