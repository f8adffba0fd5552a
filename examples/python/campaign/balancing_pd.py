"""The Python PD the campaign example's scenario names (controller type python, module
balancing_pd, class BalancingPd): F = kp_theta*theta + kd_theta*theta_dot + kp_x*x + kd_x*x_dot."""


class BalancingPd:
    """The parameters are the scenario's controller fields (kp_theta, kd_theta, kp_x, kd_x)."""

    def __init__(self, kp_theta=40.0, kd_theta=4.0, kp_x=1.0, kd_x=2.0):
        self.gains = (kp_theta, kd_theta, kp_x, kd_x)

    def reset(self):
        pass

    def update(self, sensed):
        kp_theta, kd_theta, kp_x, kd_x = self.gains
        return kp_theta * sensed.theta + kd_theta * sensed.theta_dot + kp_x * sensed.x + kd_x * sensed.x_dot
