from wiper_control import Command, Controller


class Left(Controller):
    def on_tick(self, arms):
        return [(0.0, 0.0, 0.0), (0.1, 0.0, 0.0)]


class Right:  # a protocol class: no base, an on_tick of its own
    def on_tick(self, arms):
        return Command((0.2, 0.0), (0.0, 0.0), (0.0, 0.0))
