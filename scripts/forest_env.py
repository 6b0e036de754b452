#!/usr/bin/env python3
"""A gym-style task on quadrotor_sim.core: M drones fly through the forest of
config/worlds/forest.yaml on what their depth cameras see, stepped together
in one World. numpy only; no learning library.

    rosrun quadrotor_sim forest_env.py [--envs M] [--seconds S] [--seed N]

ForestEnv follows Gymnasium's vector-environment convention: reset(seed)
returns (observations, infos); step(actions) returns (observations,
rewards, terminations, truncations, infos); a vehicle whose episode ended
starts a new one on its next step, as Gymnasium 1.x does by default, and
flies that step's action from the new start (Gymnasium would ignore it).

  observation  a dict of arrays: "depth", M x 48 x 64 float32 z-depths (m)
               of a forward 64 x 48 camera at 30 Hz (87 deg across; nothing
               within 10 m reads 10, nearer than 0.28 m reads 0), and
               "state", M x 6: the lateral offset y (m), the height error
               z - z* (m) and the world velocity (m/s), and the distance
               left to the goal line (m)
  action       M x 2 in [-1, 1]: forward speed 0 to 3 m/s and sideways
               speed -2 to 2 m/s (world x, y), flown by the cascade at
               velocity level with the height held at z* and the heading 0
  reward       the metres gained along x each control step, +10 on
               reaching the goal line, -10 on touching a trunk, which ends
               the episode as reaching the line does; an episode is
               truncated after `episode_seconds`

Run as a script, it flies the drones for a while with two policies, straight
ahead and a depth-steering one (head for the widest gap the camera sees),
and prints each one's mean return, episodes finished, goals and contacts.
"""
import argparse
import math
import os

import numpy as np
import rospkg

from quadrotor_sim import core
from quadrotor_sim.envs.tasks import rotate

REPO = rospkg.RosPack().get_path("quadrotor_sim")
# The default airframe with a small forward depth camera: a variant of it
# (`base:`) given as text.
CAMERA_AIRFRAME = """
base: {base}
sensors:
  depth_camera: {{enabled: true, rate: 30.0, width: 64, height: 48, mounting: {{position: [0.1, 0.0, 0.0]}}}}
"""


def world_velocity(states):
    """Each row's body velocity (u, v, w) turned into the world by its
    attitude quaternion (qw, qx, qy, qz): v_world = R(q) v_body."""
    return rotate(states[:, 3:7], states[:, 7:10])


class ForestEnv:
    ACTION_LOW = np.array([0.0, -2.0])   # m/s forward, sideways
    ACTION_HIGH = np.array([3.0, 2.0])

    def __init__(self, num_envs=16, altitude=1.75, goal_x=30.0, start_width=40.0, control_dt=0.02,
                 episode_seconds=30.0, seed=0):
        airframes = os.path.join(REPO, "config", "airframes")
        self.airframe = core.parse_airframe(
            CAMERA_AIRFRAME.format(base=os.path.join(airframes, "hummingbird_x.yaml")), "forest_env camera")
        # Each drone flies its own episode: no contacts between them.
        self.world = core.World(dt=0.001, world=os.path.join(REPO, "config", "worlds", "forest.yaml"),
                                collisions=False)
        self.num_envs = num_envs
        self.altitude, self.goal_x, self.start_width = altitude, goal_x, start_width
        self.world.add_vehicles(self.airframe, np.tile([0.0, 0.0, altitude], (num_envs, 1)), start_at_hover=True,
                                command_timeout=1e300)
        self.controllers = core.Controllers(self.world,
                                            core.load_controller_params(os.path.join(REPO, "config",
                                                                                     "controller.yaml")))
        self.steps_per_action = int(round(control_dt / self.world.dt))
        self.control_dt = self.steps_per_action * self.world.dt
        self.max_steps = int(round(episode_seconds / self.control_dt))
        self.rng = np.random.default_rng(seed)
        self.elapsed = np.zeros(num_envs, dtype=int)
        self.done = np.zeros(num_envs, dtype=bool)
        self.depth = np.empty((num_envs, 48, 64), dtype=np.float32)
        self.hover = np.tile(self.airframe.hover_speeds(), (num_envs, 1))

    def _start(self, which):
        """Each chosen vehicle at x = 0, a random y, hovering at z*, level."""
        self.world.reset(which)
        self.controllers.reset(which)
        x = self.world.states()
        x[which, 1] = self.rng.uniform(-0.5, 0.5, int(np.count_nonzero(which))) * self.start_width
        self.world.place(x, rotor_speeds=self.hover, which=which)
        self.elapsed[which] = 0

    def _observe(self):
        self.world.depth_images(out=self.depth)
        depth = np.nan_to_num(self.depth, nan=10.0, posinf=10.0, neginf=0.0)
        x = self.world.states()
        state = np.column_stack([x[:, 1], x[:, 2] - self.altitude, world_velocity(x), self.goal_x - x[:, 0]])
        return {"depth": depth, "state": state}

    def reset(self, seed=None):
        if seed is not None:
            self.rng = np.random.default_rng(seed)
        self._start(np.ones(self.num_envs, dtype=bool))
        self.world.step(self.steps_per_action)  # a first image
        self.done[:] = False
        return self._observe(), {}

    def step(self, actions):
        actions = np.clip(np.asarray(actions, dtype=float).reshape(self.num_envs, 2), -1.0, 1.0)
        # Those that finished last step start again now (Gymnasium's next-step autoreset).
        restarting = self.done.copy()
        if restarting.any():
            self._start(restarting)
        speed = self.ACTION_LOW + 0.5 * (actions + 1.0) * (self.ACTION_HIGH - self.ACTION_LOW)
        x0 = self.world.states()[:, 0].copy()
        touched = np.zeros(self.num_envs, dtype=bool)
        for _ in range(self.steps_per_action):
            x = self.world.states()
            # Velocity level: vx, vy, vz (the height held), yaw 0.
            vz = 1.5 * (self.altitude - x[:, 2])
            self.controllers.update("velocity", np.column_stack([speed, vz, np.zeros(self.num_envs)]), self.world.dt)
            self.world.step()
            touched |= self.world.collided() | self.world.crashed()
        x = self.world.states()[:, 0]
        self.elapsed += 1
        reached = x >= self.goal_x
        terminated = (touched | reached) & ~restarting
        truncated = (self.elapsed >= self.max_steps) & ~terminated & ~restarting
        rewards = np.where(restarting, 0.0, x - x0) + 10.0 * (reached & terminated) - 10.0 * (touched & terminated)
        self.done = terminated | truncated
        infos = {"reached": reached & terminated, "touched": touched & terminated}
        return self._observe(), rewards, terminated, truncated, infos


def straight(obs):
    """Full speed ahead, whatever the camera sees."""
    return np.tile([1.0 / 3.0, 0.0], (len(obs["state"]), 1))  # 2 m/s forward


def gap_steering(obs, fx=64 / 2 / math.tan(1.518 / 2)):
    """Heads for the widest gap: for each image column the nearest depth of
    the middle rows, eased by its neighbours (the drone's width), the
    column with the most room (less a cost of turning) chosen, and the
    speed set by the room straight ahead."""
    depth = obs["depth"][:, 16:32, :].min(axis=1)                   # M x 64
    room = np.minimum.reduce([np.roll(depth, k, axis=1) for k in range(-4, 5)])
    room[:, :4] = room[:, -4:] = 0.0                                 # the rolled-over edges
    u = np.arange(depth.shape[1])
    bearing = np.arctan((0.5 * (depth.shape[1] - 1) - u) / fx)       # rad, left positive (image u right)
    best = np.argmax(room - 3.0 * np.abs(bearing)[None, :], axis=1)
    ahead = room[:, depth.shape[1] // 2]
    speed = np.clip(0.4 * ahead, 0.5, 2.0)
    vx, vy = speed * np.cos(bearing[best]), speed * np.sin(bearing[best])
    # Back to [-1, 1]: forward 0 to 3, sideways -2 to 2 m/s.
    return np.column_stack([vx / 1.5 - 1.0, vy / 2.0])


def evaluate(env, policy, seconds, seed):
    obs, _ = env.reset(seed=seed)
    total = np.zeros(env.num_envs)
    returns, goals, contacts = [], 0, 0
    for _ in range(int(round(seconds / env.control_dt))):
        obs, rewards, terminated, truncated, infos = env.step(policy(obs))
        total += rewards
        for i in np.flatnonzero(terminated | truncated):
            returns.append(total[i])
            total[i] = 0.0
        goals += int(np.count_nonzero(infos["reached"]))
        contacts += int(np.count_nonzero(infos["touched"]))
    return {"mean_return": float(np.mean(returns)) if returns else float("nan"), "episodes": len(returns),
            "goals": goals, "contacts": contacts}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--envs", type=int, default=16)
    parser.add_argument("--seconds", type=float, default=60.0, help="sim seconds each policy flies")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    env = ForestEnv(num_envs=args.envs, seed=args.seed)
    for name, policy in (("straight", straight), ("gap_steering", gap_steering)):
        r = evaluate(env, policy, args.seconds, args.seed)
        print("%-13s mean return %7.2f over %d episodes: %d goals, %d contacts" %
              (name, r["mean_return"], r["episodes"], r["goals"], r["contacts"]))


if __name__ == "__main__":
    main()
