from wiper_control import Controller


class Forgetful(Controller):
    def on_impact(self, event):
        pass
