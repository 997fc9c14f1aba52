from wiper_control import Controller


class Scalar(Controller):
    def on_tick(self, arms):
        return 0.25
