from wiper_control import Controller


class Broken(Controller):
    def on_tick(self, arms)
        return None
