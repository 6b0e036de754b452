"""The action levels of quadrotor_sim.envs: each maps an action in
[-1, 1]^k per vehicle to the command the World or the cascade controller
takes, with 0 a hover where a level has a thrust.

  rotor_speeds  k = rotors: -1 the airframe's lowest rotor speed, +1 its highest
  rates         p, q, r (body, times the controller's max_rate) and the collective
                thrust (1 + a) m g: 0 hovers, -1 is none, +1 twice the weight
  attitude      roll, pitch (times the controller's max_tilt), yaw (times pi) and
                the thrust as `rates`; flown by the cascade's attitude stage
  velocity      vx, vy (times max_speed_xy), vz (times max_speed_z), world, and
                the yaw (times pi); flown by the cascade's velocity stage
"""
import math

import numpy as np

from quadrotor_sim import core

LEVELS = ("rotor_speeds", "rates", "attitude", "velocity")


class ActionLevel:
    """One level's scaling: `apply(actions)` commands every vehicle."""

    def __init__(self, level, world, airframe, controllers, params, control_dt):
        if level not in LEVELS:
            raise ValueError("action_level '%s' is not one of %s" % (level, ", ".join(LEVELS)))
        self.level, self.world, self.controllers, self.control_dt = level, world, controllers, control_dt
        self.size = airframe.rotor_count if level == "rotor_speeds" else 4
        self.lo, self.hi = airframe.min_speed, airframe.max_speed
        m = len(world)
        self.weight = np.full(m, airframe.mass * airframe.gravity)
        if params is not None:
            self.max_rate = np.asarray(params.max_rate, dtype=float)
            self.max_tilt, self.max_speed = params.max_tilt, (params.max_speed_xy, params.max_speed_z)
        self.references = np.empty((m, 5 if level == "attitude" else 4))
        self.speeds = np.empty((m, airframe.rotor_count))

    def apply(self, a):
        """Commands each vehicle from its row of `a` (M x size, clipped to [-1, 1])."""
        a = np.clip(a, -1.0, 1.0)
        if self.level == "rotor_speeds":
            self.world.command_rotor_speeds(self.lo + 0.5 * (a + 1.0) * (self.hi - self.lo))
            return
        r = self.references
        if self.level == "rates":
            r[:, 0:3] = a[:, 0:3] * self.max_rate
            r[:, 3] = (1.0 + a[:, 3]) * self.weight
        elif self.level == "attitude":
            r[:, 0:4] = core.quaternions_from_euler(a[:, 0] * self.max_tilt, a[:, 1] * self.max_tilt, a[:, 2] * math.pi)
            r[:, 4] = (1.0 + a[:, 3]) * self.weight
        else:
            r[:, 0:2] = a[:, 0:2] * self.max_speed[0]
            r[:, 2] = a[:, 2] * self.max_speed[1]
            r[:, 3] = a[:, 3] * math.pi
        self.controllers.update(self.level, r, self.control_dt, out=self.speeds)
