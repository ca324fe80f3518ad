"""dfdrl from Python: a case's flow-control environment in Gymnasium's shape (docs/python.md).

    import dfdrl
    env = dfdrl.FlowControlEnv(case="tutorials/cylinder2D/Re100-quick")
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step([0.3])

The flow runs in this process (no restart per action); the GIL is released while it steps.
FlowControlEnv subclasses gymnasium.Env when gymnasium can be imported, and has the same
interface without it.  VectorFlowControlEnv steps several flows of one case side by side, one
thread each, as dfTrain's environments.
"""
import numpy as np

from ._dfdrl import Controller, DivergenceError, InputError, IOError, MeshError, __version__, export_policy
from . import _dfdrl
from .policy import ExportedPolicy, StateLifting

__all__ = ["FlowControlEnv", "VectorFlowControlEnv", "Controller", "ExportedPolicy", "StateLifting",
           "export_policy", "Box", "InputError", "IOError", "MeshError", "DivergenceError", "__version__"]

try:
    import gymnasium as _gym
    from gymnasium.spaces import Box
    _EnvBase = _gym.Env
except ImportError:  # the same interface without gymnasium
    _gym = None

    class Box:
        """A box of R^n, as gymnasium.spaces.Box for what this module uses."""

        def __init__(self, low, high, shape=None, dtype=np.float64, seed=None):
            self.dtype = np.dtype(dtype)
            shape = tuple(shape) if shape is not None else np.shape(low)
            self.low = np.broadcast_to(np.asarray(low, self.dtype), shape).copy()
            self.high = np.broadcast_to(np.asarray(high, self.dtype), shape).copy()
            self.shape = shape
            self._rng = np.random.default_rng(seed)

        def seed(self, seed=None):
            self._rng = np.random.default_rng(seed)

        def sample(self):
            low = np.where(np.isfinite(self.low), self.low, -1.0)
            high = np.where(np.isfinite(self.high), self.high, 1.0)
            return self._rng.uniform(low, high).astype(self.dtype)

        def contains(self, x):
            x = np.asarray(x)
            return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

        def __repr__(self):
            return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"

    class _EnvBase:
        metadata = {"render_modes": []}
        render_mode = None

        def close(self):
            pass

        @property
        def unwrapped(self):
            return self


_STATES = ("sensors", "agent")


def _core(case, count, state):
    if state not in _STATES:
        raise ValueError(f"state must be one of {_STATES}, not {state!r}")
    return _dfdrl.Environments(str(case), count, state == "agent")


def _spaces(core):
    observation = Box(-np.inf, np.inf, shape=(core.observation_size,), dtype=np.float64)
    action = Box(-1.0, 1.0, shape=(core.action_size,), dtype=np.float64)
    return observation, action


class FlowControlEnv(_EnvBase):
    """One flow of a case folder (mesh, stored uncontrolled state, constant/sensorProperties and
    controlProperties: what dfTrain reads), as a Gymnasium environment.

    state="sensors": the observation is the sensor readings at the end of each action period.
    state="agent": the state the case's agent sees (constant/agentProperties `state:`, e.g. the
    dynamic feature of the last 30 readings and actions, with its running standardisation).
    Actions are in [-1, 1]^n, one component per actuator of controlProperties (n = 1 for the paper's
    jets; clipped, then scaled by each actuator's maxAmplitude, as in dfTrain); the reward is
    dfTrain's; `truncated` comes after `actions_per_episode` actions; info holds the period's means
    (Cd, Cl, ...), each actuator's amplitude and report (`amplitude` and `Qstar` for the jets alone,
    `amplitude_<name>`, ... for several; docs/control.md) and the time.
    """

    metadata = {"render_modes": []}

    def __init__(self, case, state="sensors"):
        self._core = _core(case, 1, state)
        self.observation_space, self.action_space = _spaces(self._core)
        self.case = str(case)
        self.state = state

    @property
    def core(self):
        """The C++ environments (sizes, action_scale, baseline_drag, describe())."""
        return self._core

    def freeze_statistics(self, frozen=True):
        """As VectorFlowControlEnv.freeze_statistics."""
        self._core.freeze_statistics(frozen)

    def reset(self, *, seed=None, options=None):
        if _gym is not None:
            super().reset(seed=seed)
        obs = self._core.reset([seed])
        return obs[0], {"time": self._core.initial_time}

    def step(self, action):
        action = np.asarray(action, dtype=np.float64).reshape(1, -1)
        obs, reward, terminated, truncated, infos = self._core.step(action)
        return obs[0], float(reward[0]), bool(terminated[0]), bool(truncated[0]), infos[0]

    def render(self):
        return None

    def close(self):
        self._core = None


class VectorFlowControlEnv:
    """`num_envs` flows of one case side by side, one thread each (as dfTrain's `environments`),
    with one state lifter for all when state="agent" (one history per flow, shared statistics).

    reset(seed) -> (obs[num_envs, n], infos); step(actions[num_envs, m]) -> (obs, rewards,
    terminated, truncated, infos), NumPy arrays with one row per flow.  The flows run in lockstep
    and episodes have equal lengths, so there is no automatic reset: call reset() after truncation.
    A seed s seeds flow i with s + i.
    """

    def __init__(self, case, num_envs=2, state="sensors"):
        self._core = _core(case, int(num_envs), state)
        self.num_envs = self._core.count
        self.single_observation_space, self.single_action_space = _spaces(self._core)
        self.observation_space = Box(-np.inf, np.inf, shape=(self.num_envs, self._core.observation_size))
        self.action_space = Box(-1.0, 1.0, shape=(self.num_envs, self._core.action_size))

    @property
    def core(self):
        return self._core

    def freeze_statistics(self, frozen=True):
        """Stops (or restarts) the running standardisation of state="agent": an off-policy learner
        that stores states should freeze them once they have settled, or its replay buffer holds
        states scaled differently (dfTrain stores unscaled states instead; rl/StateLifter.hpp)."""
        self._core.freeze_statistics(frozen)

    def reset(self, *, seed=None, options=None):
        seeds = [None if seed is None else int(seed) + i for i in range(self.num_envs)]
        return self._core.reset(seeds), {"time": np.full(self.num_envs, self._core.initial_time)}

    def step(self, actions):
        actions = np.asarray(actions, dtype=np.float64).reshape(self.num_envs, -1)
        obs, rewards, terminated, truncated, infos = self._core.step(actions)
        return obs, rewards, np.asarray(terminated), np.asarray(truncated), infos

    def close(self):
        self._core = None
