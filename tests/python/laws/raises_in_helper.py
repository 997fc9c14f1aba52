from wiper_control import Command, Controller


class Planner(Controller):
    def on_impact(self, event):
        self.plan(event)

    def plan(self, event):
        return {}[event.arm]

    def on_tick(self, arms):
        return Command((0.0, 0.0), (0.0, 0.0), (0.0, 0.0))
