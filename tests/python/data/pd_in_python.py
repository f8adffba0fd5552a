"""The built-in PD controller (controllers/baselines/pd_controller.cc) in Python, term by term in
the same order, so its forces are bit-identical; and controllers that fail in each way the tests
expect a clear error for."""

import math


class PdInPython:
    """F = kp_theta*theta + kd_theta*theta_dot + kp_x*x + kd_x*x_dot, with the built-in PD's channels."""

    def __init__(self, kp_theta=40.0, kd_theta=4.0, kp_x=1.0, kd_x=2.0):
        self.gains = (kp_theta, kd_theta, kp_x, kd_x)
        self.reset()

    def reset(self):
        self.last = {"force_theta": 0.0, "force_theta_dot": 0.0, "force_x": 0.0, "force_x_dot": 0.0, "force": 0.0}

    def update(self, sensed):
        kp_theta, kd_theta, kp_x, kd_x = self.gains
        terms = (kp_theta * sensed.theta, kd_theta * sensed.theta_dot, kp_x * sensed.x, kd_x * sensed.x_dot)
        force = terms[0] + terms[1] + terms[2] + terms[3]
        self.last = {"force_theta": terms[0], "force_theta_dot": terms[1], "force_x": terms[2],
                     "force_x_dot": terms[3], "force": force}
        return force

    def channels(self):
        return self.last


class RaisesAtSecondUpdate(PdInPython):
    def reset(self):
        super().reset()
        self.updates = 0

    def update(self, sensed):
        self.updates += 1
        if self.updates == 2:
            return 1.0 / 0.0
        return super().update(sensed)


class ReturnsNan(PdInPython):
    def update(self, sensed):
        return math.nan if sensed.t > 0.01 else 0.0


class ReturnsText:
    def reset(self):
        pass

    def update(self, sensed):
        return "push"


class NoUpdate:
    def __init__(self, **gains):
        pass

    def reset(self):
        pass


class BadChannelName(PdInPython):
    def channels(self):
        return {"Force": 0.0}


class ChangesChannels(PdInPython):
    def channels(self):
        return dict(self.last, extra=1.0) if self.last["force"] != 0.0 else self.last
