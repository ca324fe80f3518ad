#!/usr/bin/env python3
"""A small Soft Actor-Critic in PyTorch, trained on a dfdrl case through the Python module.

    /usr/bin/python3 trainSac.py CASE [--episodes N] [--envs K] [--seed S] [--output DIR]

CASE is a case folder ready for dfTrain (mesh, the stored uncontrolled state; ./Allrun makes one
from the quick tutorial).  The flows step in C++ (VectorFlowControlEnv, one thread per flow);
the agent sees the case's own state, the dynamic feature of constant/agentProperties
(state="agent"); everything else (networks, learning) is plain PyTorch, so any other Python
library could stand in its place.  Writes OUTPUT/learningCurve.dat (episode, return, mean C_D)
and OUTPUT/actor.pt.  The hyper-parameters are those of the quick tutorial's agentProperties.
"""
import argparse
import os
import sys
import time

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

import dfdrl


def mlp(inputs, outputs, hidden=(128, 128)):
    layers, size = [], inputs
    for h in hidden:
        layers += [nn.Linear(size, h), nn.ReLU()]
        size = h
    layers.append(nn.Linear(size, outputs))
    return nn.Sequential(*layers)


class Actor(nn.Module):
    """tanh-squashed Gaussian: mean and log std from one network."""

    def __init__(self, states, actions):
        super().__init__()
        self.net = mlp(states, 2 * actions)

    def forward(self, s, deterministic=False):
        mu, log_std = self.net(s).chunk(2, dim=-1)
        if deterministic:
            return torch.tanh(mu), None
        std = log_std.clamp(-20.0, 2.0).exp()
        u = mu + std * torch.randn_like(mu)
        a = torch.tanh(u)
        # log pi with the change of variables, in the stable form of log(1 - tanh^2 u)
        log_prob = (torch.distributions.Normal(mu, std).log_prob(u)
                    - 2.0 * (np.log(2.0) - u - F.softplus(-2.0 * u))).sum(-1)
        return a, log_prob


class Replay:
    def __init__(self, states, actions, size):
        self.s = np.zeros((size, states), np.float32)
        self.a = np.zeros((size, actions), np.float32)
        self.r = np.zeros(size, np.float32)
        self.s2 = np.zeros((size, states), np.float32)
        self.n, self.i, self.size = 0, 0, size

    def add(self, s, a, r, s2):
        self.s[self.i], self.a[self.i], self.r[self.i], self.s2[self.i] = s, a, r, s2
        self.i = (self.i + 1) % self.size
        self.n = min(self.n + 1, self.size)

    def sample(self, batch, rng):
        k = rng.integers(0, self.n, batch)
        return [torch.as_tensor(x[k]) for x in (self.s, self.a, self.r, self.s2)]


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("case")
    p.add_argument("--episodes", type=int, default=40)
    p.add_argument("--envs", type=int, default=2)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--output", default="python-training")
    p.add_argument("--max-actions", type=int, default=0, help="stop after this many actions (a smoke test)")
    args = p.parse_args()

    torch.manual_seed(args.seed)
    rng = np.random.default_rng(args.seed)
    env = dfdrl.VectorFlowControlEnv(args.case, num_envs=args.envs, state="agent")
    n_s, n_a = env.single_observation_space.shape[0], env.single_action_space.shape[0]
    gamma, tau, batch, warmup = 0.97, 0.005, 128, 200
    actor = Actor(n_s, n_a)
    critics = [mlp(n_s + n_a, 1) for _ in range(2)]
    targets = [mlp(n_s + n_a, 1) for _ in range(2)]
    for c, t in zip(critics, targets):
        t.load_state_dict(c.state_dict())
    log_alpha = torch.tensor(np.log(0.2), requires_grad=True)
    opt_actor = torch.optim.Adam(actor.parameters(), lr=3e-4)
    opt_critic = torch.optim.Adam([w for c in critics for w in c.parameters()], lr=2e-4)
    opt_alpha = torch.optim.Adam([log_alpha], lr=3e-4)
    replay = Replay(n_s, n_a, 20000)

    def q(nets, s, a):
        x = torch.cat([s, a], -1)
        return [n(x).squeeze(-1) for n in nets]

    def update():
        s, a, r, s2 = replay.sample(batch, rng)
        alpha = log_alpha.exp().detach()
        with torch.no_grad():  # the episodes end by a time limit only: always bootstrap
            a2, logp2 = actor(s2)
            y = r + gamma * (torch.min(*q(targets, s2, a2)) - alpha * logp2)
        loss_q = sum(F.mse_loss(qi, y) for qi in q(critics, s, a)) / 2
        opt_critic.zero_grad()
        loss_q.backward()
        opt_critic.step()
        a_new, logp = actor(s)
        loss_pi = (alpha * logp - torch.min(*q(critics, s, a_new))).mean()
        opt_actor.zero_grad()
        loss_pi.backward()
        opt_actor.step()
        loss_alpha = -(log_alpha * (logp.detach() - n_a)).mean()  # target entropy -dim(A)
        opt_alpha.zero_grad()
        loss_alpha.backward()
        opt_alpha.step()
        with torch.no_grad():
            for c, t in zip(critics, targets):
                for w, wt in zip(c.parameters(), t.parameters()):
                    wt.mul_(1 - tau).add_(tau * w)

    os.makedirs(args.output, exist_ok=True)
    curve = open(os.path.join(args.output, "learningCurve.dat"), "w")
    curve.write("# episode return meanCd\n")
    steps, start = 0, time.time()
    for round_ in range(0, args.episodes, args.envs):
        s, _ = env.reset(seed=args.seed + round_)
        returns, cd, done = np.zeros(args.envs), [], False
        while not done:
            if steps < warmup:  # random actions; then the standardisation is frozen (docs/python.md)
                a = rng.uniform(-1.0, 1.0, (args.envs, n_a))
            else:
                with torch.no_grad():
                    a = actor(torch.as_tensor(s, dtype=torch.float32))[0].numpy().astype(np.float64)
            s2, r, _, truncated, infos = env.step(a)
            for i in range(args.envs):
                replay.add(s[i], a[i], r[i], s2[i])
                steps += 1
                if steps == warmup:
                    env.freeze_statistics()
                if steps >= warmup and replay.n >= batch:
                    update()
            returns += r
            cd.append([info["Cd"] for info in infos])
            s, done = s2, bool(truncated.all())
            if args.max_actions and steps >= args.max_actions:
                done = True
        for i in range(args.envs):
            mean_cd = float(np.mean([c[i] for c in cd]))
            curve.write(f"{round_ + i + 1} {returns[i]:.6f} {mean_cd:.6f}\n")
            print(f"episode {round_ + i + 1:4d}  return {returns[i]:+8.3f}  Cd {mean_cd:.4f}"
                  f"  ({time.time() - start:.0f} s)", flush=True)
        if args.max_actions and steps >= args.max_actions:
            break
    curve.close()
    torch.save(actor.state_dict(), os.path.join(args.output, "actor.pt"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
