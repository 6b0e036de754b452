"""quadrotor_sim.envs: M drones as one vector environment, in the shape of
Gymnasium 1.x's vector API, on quadrotor_sim.core (one World, the cascade
controller for the higher action levels). numpy only: Gymnasium is not
needed, and where it is installed the class is a gymnasium.vector.VectorEnv,
its spaces are Gymnasium's, and the tasks are registered
(gymnasium.make_vec("quadrotor_sim/Hover-v0", num_envs=M)).

    from quadrotor_sim.envs import VectorEnv
    env = VectorEnv(task="hover", num_envs=4096, action_level="rates", seed=0)
    obs, infos = env.reset(seed=0)
    obs, rewards, terminations, truncations, infos = env.step(env.action_space.sample())

A vehicle whose episode ended starts its next one on its next step, as in
Gymnasium 1.x's default next-step autoreset, with one difference: that
step's action is flown for one control step from the new start rather than
ignored, so its observation is one control step into the new episode (its
reward 0, neither flag set). Each episode starts from the task's random
start (tasks.py) and, for an airframe file with distributions
(docs/airframe_keys.md "Randomised airframes"), on an airframe drawn again
for the episode from the environment's seed, the vehicle's index and its
episode (reset(seed=s) starts the episodes' draws again from s).
"""
import json
import os

import numpy as np
import rospkg

from quadrotor_sim import core

from . import spaces
from .actions import LEVELS, ActionLevel
from .tasks import TASKS

try:  # Gymnasium 1.x, where installed
    import gymnasium as _gym
    _Base = _gym.vector.VectorEnv
except ImportError:
    _gym = None
    _Base = object

__all__ = ["VectorEnv", "LEVELS", "TASKS"]


def _repo_file(*parts):
    return os.path.join(rospkg.RosPack().get_path("quadrotor_sim"), *parts)


class VectorEnv(_Base):
    """num_envs drones of one airframe flying `task` (hover, waypoints,
    forest) at `action_level` (rotor_speeds, rates, attitude, velocity),
    actions at control_rate Hz over physics at 1/dt, on `threads` threads
    (0: every core); `sensors` names sensors of core.SENSOR_COLUMNS whose
    latest readings (their columns but t) follow the state row."""

    metadata = {"autoreset_mode": "next_step", "render_modes": []}

    def __init__(self, task="hover", num_envs=1, action_level="rates", seed=0, airframe=None, controller=None,
                 dt=0.001, control_rate=100.0, episode_seconds=None, threads=0, sensors=()):
        if task not in TASKS:
            raise ValueError("task '%s' is not one of %s" % (task, ", ".join(TASKS)))
        if int(num_envs) < 1:
            raise ValueError("num_envs must be >= 1, got %s" % num_envs)
        self.num_envs = int(num_envs)
        self.rng = np.random.default_rng(seed)
        self.task = TASKS[task](self.num_envs, self.rng)
        airframe_path = airframe or _repo_file("config", "airframes", "hummingbird_x.yaml")
        self.airframe = core.load_airframe(airframe_path)
        world_file = self.task.world_path(_repo_file()) if hasattr(self.task, "world_path") else ""
        self.has_world = bool(world_file)
        # Each drone flies its own episode: no contacts between them.
        # The World's seed draws a randomised airframe's vehicles (docs/airframe_keys.md).
        self.world = core.World(dt=dt, threads=threads or _cores(), collisions=False, world=world_file,
                                odom_rate=0.0, status_rate=0.0, seed=int(seed))
        unknown = [name for name in sensors if name not in core.SENSOR_COLUMNS]
        if unknown:
            raise ValueError("sensors: no sensor %s (the sensors: %s)" % (", ".join(unknown),
                                                                          ", ".join(sorted(core.SENSOR_COLUMNS))))
        # Each named sensor's latest reading (its columns but t) after the state row.
        self.sensor_names = tuple(sensors)
        camera = getattr(self.task, "camera", None) is not None
        if camera:
            self.airframe = core.parse_airframe(_camera_variant(airframe_path, self.task.camera), airframe_path)
        self.world.add_vehicles(self.airframe, np.tile([0.0, 0.0, 1.0], (self.num_envs, 1)), start_at_hover=True,
                                command_timeout=1e300, sensors=camera or bool(self.sensor_names))
        params = None
        if action_level != "rotor_speeds":
            # The airframe's own gains where it has them (the controller node's rule).
            params = core.load_controller_params(
                controller or core.controller_file_for(airframe_path, _repo_file("config", "controller.yaml")))
            self.controllers = core.Controllers(self.world, params)
        else:
            self.controllers = None
        steps = int(round(1.0 / (control_rate * self.world.dt)))
        if steps < 1:
            raise ValueError("control_rate %g Hz is above the physics rate %g Hz" % (control_rate, 1.0 / dt))
        self.steps_per_action = steps
        self.control_dt = steps * self.world.dt
        self.actions = ActionLevel(action_level, self.world, self.airframe, self.controllers, params,
                                   self.control_dt)
        self.action_level = action_level
        seconds = self.task.episode_seconds if episode_seconds is None else episode_seconds
        self.max_steps = max(1, int(round(seconds / self.control_dt)))

        self.single_action_space = spaces.box(-1.0, 1.0, (self.actions.size,), np.float32)
        extra = sum(len(core.SENSOR_COLUMNS[name]) - 1 for name in self.sensor_names)
        self.single_observation_space = self.task.observation_space(extra)
        self.action_space = spaces.batched(self.single_action_space, self.num_envs)
        self.observation_space = spaces.batched(self.single_observation_space, self.num_envs)

        self.states = np.empty((self.num_envs, len(core.STATE_COLUMNS)))
        self.touched = np.zeros(self.num_envs, dtype=bool)
        self.every = np.ones(self.num_envs, dtype=bool)  # the infos' masks: every entry holds
        self.every.flags.writeable = False
        self.elapsed = np.zeros(self.num_envs, dtype=int)
        self.done = np.zeros(self.num_envs, dtype=bool)
        self.hover = np.tile(self.airframe.hover_speeds(), (self.num_envs, 1))
        # A randomised airframe: each episode on a new draw of it, its hover and weight its own.
        self.randomised = self.airframe.randomised
        if self.randomised:
            self._drawn(np.ones(self.num_envs, dtype=bool))
        self.closed = False

    # Gymnasium's vector API -------------------------------------------------------------------------
    def reset(self, seed=None, options=None):
        """Every vehicle starts an episode: (observations, infos)."""
        episode = None
        if seed is not None:
            self.rng = np.random.default_rng(seed)
            self.task.rng = self.rng
            self.action_space.seed(seed)
            # The airframes' draws start again from the seed too.
            episode = (int(seed) + 1) << 24
        self._start(np.ones(self.num_envs, dtype=bool), episode)
        self.done[:] = False
        return self._observe(), {}

    def step(self, actions):
        """(observations, rewards, terminations, truncations, infos) after
        one control step of every vehicle; a vehicle that finished at the
        last step starts again first and flies its action from the new start
        (next-step autoreset, the action not ignored: see the module's doc)."""
        actions = np.asarray(actions, dtype=float)
        if actions.shape != (self.num_envs, self.actions.size):
            raise ValueError("step: the actions must be %d x %d, got %s"
                             % (self.num_envs, self.actions.size, tuple(actions.shape)))
        if not np.all(np.isfinite(actions)):
            raise ValueError("step: the actions must be finite (row %d is not)"
                             % int(np.flatnonzero(~np.all(np.isfinite(actions), axis=1))[0]))
        restarting = self.done.copy()
        if restarting.any():
            self._start(restarting)
        before = self.states.copy()
        self.actions.apply(actions)
        self._advance()
        self.elapsed += 1
        rewards, terminated, infos = self.task.reward(self, before)
        terminated &= ~restarting
        truncated = (self.elapsed >= self.max_steps) & ~terminated & ~restarting
        rewards = np.where(restarting, 0.0, rewards)
        self.done = terminated | truncated
        if restarting.any():
            infos = {k: v & ~restarting for k, v in infos.items()}
        infos.update({"_" + k: self.every for k in list(infos)})
        return self._observe(), rewards, terminated, truncated, infos

    def close(self, **kwargs):
        self.closed = True

    def render(self):
        return None

    @property
    def unwrapped(self):
        return self

    # ------------------------------------------------------------------------------------------------
    def _start(self, which, episode=None):
        if self.randomised:
            self.world.reset(which, redraw=True, episode=episode)
            self._drawn(which)
        else:
            self.world.reset(which)
        if self.controllers is not None:
            self.controllers.reset(which, rebuild=self.randomised)
        # Each task's start sets every column of the chosen rows: the others' are current.
        starts = self.task.start(self, which)
        self.world.place(starts, rotor_speeds=self.hover, which=which)
        self.world.states(out=self.states)
        self.elapsed[which] = 0
        self.touched[which] = False

    def _drawn(self, which):
        """The hover speeds and weights of the chosen vehicles' drawn airframes."""
        for i in np.flatnonzero(which):
            a = self.world.airframe_of(int(i))
            self.hover[i] = a.hover_speeds()
            self.actions.weight[i] = a.mass * a.gravity

    def _advance(self):
        """The physics steps of one control step, the contacts with the world gathered."""
        if self.has_world:  # a contact in any of the steps counts
            self.touched[:] = False
            for _ in range(self.steps_per_action):
                self.world.step()
                self.touched |= self.world.collided() | self.world.crashed()
        else:
            self.world.step(self.steps_per_action)
        self.world.states(out=self.states)

    def _observe(self):
        obs = self.task.observe(self)
        if not self.sensor_names:
            return obs
        rows = [self.world.sensor(name)[:, 1:] for name in self.sensor_names]
        if isinstance(obs, dict):
            obs["state"] = np.hstack([obs["state"]] + rows)
            return obs
        return np.hstack([obs] + rows)


def _cores():
    return len(os.sched_getaffinity(0))


def _camera_variant(airframe_path, camera):
    """The airframe with a forward depth camera (a `base:` variant as text,
    its base the file's absolute path, quoted: the variant's own folder is
    the file's)."""
    return ("base: %s\nsensors:\n  depth_camera: {enabled: true, rate: %s, width: %d, height: %d, "
            "mounting: {position: [0.1, 0.0, 0.0]}}\n" % (json.dumps(os.path.abspath(airframe_path)), camera["rate"], camera["width"],
                                                           camera["height"]))


def _register():
    """The tasks as Gymnasium ids, where Gymnasium is installed."""
    if _gym is None:
        return
    for task, name in (("hover", "Hover"), ("waypoints", "Waypoints"), ("forest", "Forest")):
        env_id = "quadrotor_sim/%s-v0" % name
        if env_id not in _gym.registry:
            _gym.register(id=env_id, vector_entry_point="quadrotor_sim.envs:VectorEnv", kwargs={"task": task})


_register()
