from wiper_control import Controller


class Spinner(Controller):
    def on_tick(self, arms):
        while True:
            pass
