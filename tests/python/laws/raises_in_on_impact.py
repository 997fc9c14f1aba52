from wiper_control import Command, Controller


class Divider(Controller):
    def on_impact(self, event):
        self.last = 1.0 / (event.t_s - event.t_s)

    def on_tick(self, arms):
        return Command((0.0, 0.0), (0.0, 0.0), (0.0, 0.0))
