from wiper_control import Command, Controller, Parameter


class Inverted(Controller):
    parameters = [
        Parameter("fine", 1.0, 0.0, 2.0),
        Parameter("inverted", 1.0, 3.0, 2.0, "m", "min above max"),
    ]

    def on_tick(self, arms):
        return Command((0.0, 0.0), (0.0, 0.0), (0.0, 0.0))
