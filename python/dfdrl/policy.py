"""Exported policies (NAME.json + NAME.npz, written by `policyExport` or dfdrl.export_policy) in NumPy
or PyTorch, without the C++ side: the format is described in docs/python.md and lib/rl/PolicyExport.hpp.

    policy = ExportedPolicy("training/policy.json")
    action = policy.reset(first_observation)      # then: action = policy.act(observation)
    actor = policy.torch_actor()                  # torch.nn.Sequential: state -> (mu, log std)
"""
import json
import os

import numpy as np

FORMAT, VERSION = "dfdrl policy", 1


class StateLifting:
    """The state lifting of an exported policy, with its statistics frozen: as rl/StateLifter.hpp.

    The state is `history` rows, oldest first, flattened row by row; a row holds the sensor
    columns, then (includeActions) the actions that led to them.  An episode starts with every row
    the first reading and zero actions.
    """

    def __init__(self, state, observation_size, action_size):
        self.history = int(state["history"])
        self.sensor_scale = float(state["sensorScale"])
        self.action_scale = float(state["actionScale"])
        self.include_actions = bool(state["includeActions"])
        self.standardisation = state["standardisation"]
        if self.standardisation not in ("none", "window", "running"):
            raise ValueError(f"unknown standardisation {self.standardisation!r}")
        self.n_sensors, self.n_actions = observation_size, action_size
        mean = np.asarray(state["mean"], np.float64)
        m2 = np.asarray(state["m2"], np.float64)
        count = int(state["count"])
        sd = np.sqrt(m2 / (count - 1)) if count >= 2 else np.ones(observation_size)
        self.mean = mean
        self.inverse_std = np.where(sd > 1e-12 * (1.0 + np.abs(mean)), 1.0 / sd, 1.0)
        self.sensors = self.actions = None

    @property
    def state_size(self):
        return self.history * (self.n_sensors + (self.n_actions if self.include_actions else 0))

    def reset(self, observation):
        observation = np.asarray(observation, np.float64)
        self.sensors = np.tile(observation, (self.history, 1))
        self.actions = np.zeros((self.history, self.n_actions))
        return self.state()

    def push(self, observation, last_action):
        self.sensors = np.vstack([self.sensors[1:], np.asarray(observation, np.float64)])
        self.actions = np.vstack([self.actions[1:], np.asarray(last_action, np.float64)])
        return self.state()

    def state(self):
        s = self.sensors
        if self.standardisation == "running":
            z = (self.sensor_scale * self.inverse_std) * (s - self.mean)
        elif self.standardisation == "window":
            b = s.mean(axis=0)
            sd = np.sqrt(((s - b) ** 2).mean(axis=0))
            a = np.where(sd > 1e-12 * (1.0 + np.abs(b)), self.sensor_scale / np.where(sd > 0, sd, 1.0), 0.0)
            z = a * (s - b)
        else:
            z = self.sensor_scale * s
        rows = np.hstack([z, self.action_scale * self.actions]) if self.include_actions else z
        return rows.reshape(-1)


class ExportedPolicy:
    """An exported policy: its lifting and its actor (ReLU layers, then the means and log standard
    deviations; the action is tanh of the means), run in NumPy (float32, as the project's actor) or
    PyTorch (backend="torch")."""

    def __init__(self, path, backend="numpy"):
        with open(path) as f:
            d = json.load(f)
        if d.get("format") != FORMAT or d.get("version") != VERSION:
            raise ValueError(f"{path}: not an exported dfdrl policy of version {VERSION}")
        self.description = d
        self.observation_size, self.action_size = int(d["observationSize"]), int(d["actionSize"])
        self.layers = [int(n) for n in d["actor"]["layers"]]
        with np.load(os.path.join(os.path.dirname(os.path.abspath(path)), d["weights"])) as w:
            self.weights = [(w[f"W{l}"], w[f"b{l}"]) for l in range(len(self.layers) - 1)]
        self.lifting = StateLifting(d["state"], self.observation_size, self.action_size)
        if self.lifting.state_size != self.layers[0]:
            raise ValueError(f"{path}: the state lifting makes states of size {self.lifting.state_size}, "
                             f"the actor takes {self.layers[0]}")
        if backend not in ("numpy", "torch"):
            raise ValueError(f"backend must be 'numpy' or 'torch', not {backend!r}")
        self._torch = self.torch_actor() if backend == "torch" else None
        self._last = None

    def actor_output(self, state):
        """(mu, log std) of the actor for one state, in NumPy float32."""
        x = np.asarray(state, np.float32)
        for l, (W, b) in enumerate(self.weights):
            x = W @ x + b
            if l < len(self.weights) - 1:
                x = np.maximum(x, np.float32(0))
        return x[:self.action_size], x[self.action_size:]

    def torch_actor(self):
        """The actor as torch.nn.Sequential (Linear, ReLU, …, Linear): state -> [mu, log std]."""
        import torch

        modules = []
        for l, (W, b) in enumerate(self.weights):
            linear = torch.nn.Linear(W.shape[1], W.shape[0])
            with torch.no_grad():
                linear.weight.copy_(torch.from_numpy(W))
                linear.bias.copy_(torch.from_numpy(b))
            modules.append(linear)
            if l < len(self.weights) - 1:
                modules.append(torch.nn.ReLU())
        return torch.nn.Sequential(*modules)

    def deterministic(self, state):
        """tanh(mu(state)), as float64."""
        if self._torch is not None:
            import torch

            with torch.no_grad():
                out = self._torch(torch.as_tensor(np.asarray(state, np.float32)))
            return np.tanh(out[:self.action_size].numpy()).astype(np.float64)
        return np.tanh(self.actor_output(state)[0]).astype(np.float64)

    def reset(self, observation):
        """The first action of an episode, from its first observation."""
        self._last = self.deterministic(self.lifting.reset(observation))
        return self._last

    def act(self, observation):
        """The next action, from the observation that followed the last one."""
        if self._last is None:
            raise RuntimeError("act() before reset(): an episode starts with reset(observation)")
        self._last = self.deterministic(self.lifting.push(observation, self._last))
        return self._last
